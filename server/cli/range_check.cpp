#include "server/cli/range_check.hpp"

#include <charconv>
#include <string>

namespace repose::cli {

CLI::Validator in_range(const quantities::InputRange& q) {
  return CLI::Validator(
      [q](std::string& text) -> std::string {
        double v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (ec != std::errc() || ptr != end) return std::string(q.name) + " must be a number";
        if (!q.contains(v)) return quantities::out_of_range_message(q.name, v, q);
        return {};
      },
      q.text());
}

}  // namespace repose::cli
