// error_of: the "error" object of a JSON error answer; throws (failing the test) when the body is
// not JSON or has no "error". Test-only.
#pragma once

#include <nlohmann/json.hpp>

#include "api/http_types.hpp"

namespace repose::api {

inline nlohmann::json error_of(const Response& r) {
  return nlohmann::json::parse(r.body).at("error");
}

}  // namespace repose::api
