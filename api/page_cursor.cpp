#include "api/page_cursor.hpp"

#include <charconv>

#include "api/error.hpp"
#include "api/query.hpp"

namespace repose::api {

ParamDoc page_cursor_param(const std::string& order) {
  return {.name = "cursor",
          .type = ParamType::kString,
          .description = "the next_cursor of the previous page: this page goes on with the " +
                         order +
                         " after it, whatever arrived meanwhile (opaque; not with offset)",
          .pattern = "^[1-9][0-9]{0,17}$"};
}

std::optional<std::int64_t> param_cursor(const Request& request, const ParamDoc& cursor,
                                         const std::string& offset_name) {
  const auto text = param_string(request, cursor);
  if (!text) return std::nullopt;
  if (request.query.count(offset_name)) {
    throw ApiError(400, "bad_request",
                   "cursor and " + offset_name + " cannot be combined: a cursor says where the "
                   "page starts",
                   "cursor");
  }
  std::int64_t position = 0;
  const char* end = text->data() + text->size();
  const auto [ptr, ec] = std::from_chars(text->data(), end, position);
  if (ec != std::errc() || ptr != end || position <= 0 || text->size() > 18 ||
      (*text)[0] == '0') {
    throw ApiError(400, "bad_request",
                   "cursor '" + *text + "' is not a next_cursor this route answered", "cursor");
  }
  return position;
}

nlohmann::json next_cursor_json(const std::optional<std::int64_t>& position) {
  return position ? nlohmann::json(std::to_string(*position)) : nlohmann::json(nullptr);
}

}  // namespace repose::api
