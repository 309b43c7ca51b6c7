// The OpenAPI 3.1 document of a router's routes, generated from the route table so every routed
// path and method is listed. Stateless; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "api/router.hpp"

namespace repose::api {

nlohmann::json openapi_document(const Router& router, const std::string& version);

}  // namespace repose::api
