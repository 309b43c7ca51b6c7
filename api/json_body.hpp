// A request body as the JSON object the handlers read their fields from (api/query.hpp), with
// the limits every body shares. Stateless; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace repose::api {

// Nesting depth allowed in any JSON body (objects and arrays); the deepest valid spec needs 3.
inline constexpr int kMaxJsonDepth = 32;

// Parses the body as a JSON object: 400 on malformed JSON, a non-object, or nesting deeper than
// kMaxJsonDepth (checked on the raw text before parsing, so no deep tree is ever built).
nlohmann::json parse_json_object(const std::string& body);

}  // namespace repose::api
