// The OpenAPI 3.1 document of a router's routes, generated from the route table: every routed
// path and method, its query parameters from the same ParamDocs the handlers read them through,
// its request and response schemas, identifier operationIds (operation_id) and the service's
// limits. Stateless; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

#include "api/router.hpp"

namespace repose::api {

// The request body limit the server enforces (server/http_server.hpp kMaxBodyBytes, 413 beyond),
// as documented; the contract test (tests/openapi) sends one byte more and expects the 413.
inline constexpr std::size_t kDocumentedMaxBodyBytes = 1 << 20;

// "getJob" for GET /v1/jobs/{id}: the method, then each literal path segment (a leading version
// segment such as v1 left out) in camel case, a segment before a {parameter} in the singular.
std::string operation_id(const std::string& method, const std::string& pattern);

// Throws std::logic_error when two routes derive the same operationId.
nlohmann::json openapi_document(const Router& router, const std::string& version);

}  // namespace repose::api
