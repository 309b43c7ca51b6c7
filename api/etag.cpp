#include "api/etag.hpp"

#include <cstdint>
#include <functional>

#include "text/blank_trim.hpp"

namespace repose::api {
namespace {

std::string_view opaque(std::string_view tag) {
  if (tag.substr(0, 2) == "W/") tag.remove_prefix(2);
  return tag;
}

}  // namespace

std::string body_etag(std::string_view content_type, std::string_view body) {
  const std::size_t h = std::hash<std::string_view>{}(body) ^
                        (std::hash<std::string_view>{}(content_type)*0x9e3779b97f4a7c15ull);
  // "\"%016llx\"" without printf (every GET answer is tagged on the request's path).
  std::string tag(18, '"');
  std::uint64_t v = h;
  for (std::size_t i = 16; i > 0; --i, v >>= 4) tag[i] = "0123456789abcdef"[v & 0xf];
  return tag;
}

bool etag_matches(std::string_view if_none_match, std::string_view etag) {
  std::size_t start = 0;
  while (start <= if_none_match.size()) {
    std::size_t comma = if_none_match.find(',', start);
    if (comma == std::string_view::npos) comma = if_none_match.size();
    const std::string_view tag = text::trim_blanks(if_none_match.substr(start, comma - start));
    if (tag == "*" || (!tag.empty() && opaque(tag) == opaque(etag))) return true;
    start = comma + 1;
  }
  return false;
}

}  // namespace repose::api
