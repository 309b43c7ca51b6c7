#include "api/json_body.hpp"

#include <algorithm>
#include <string_view>

#include "api/error.hpp"

namespace repose::api {

namespace {

// Deepest nesting of [ and { outside strings; stops counting once past `limit`.
int json_depth(std::string_view text, int limit) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > limit) return deepest;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

}  // namespace

nlohmann::json parse_json_object(const std::string& body) {
  // The parser would stop at a NUL and ignore whatever follows it.
  if (body.find('\0') != std::string::npos) {
    throw ApiError(400, "bad_json", "the body contains a NUL byte");
  }
  if (json_depth(body, kMaxJsonDepth) > kMaxJsonDepth) {
    throw ApiError(400, "bad_json",
                   "the body nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  }
  nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded()) throw ApiError(400, "bad_json", "the body is not valid JSON");
  if (!j.is_object()) throw ApiError(400, "bad_json", "the body must be a JSON object");
  return j;
}

}  // namespace repose::api
