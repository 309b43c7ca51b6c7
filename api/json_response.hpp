// The one way a handler turns a JSON value into a response body. Serialising never throws: a
// string that is not valid UTF-8 (which validation at the edge should already have refused) is
// written with U+FFFD in place of its bad bytes rather than aborting the request.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "api/http_types.hpp"

namespace repose::api {

std::string json_text(const nlohmann::json& value);
Response json_response(int status, const nlohmann::json& body);

}  // namespace repose::api
