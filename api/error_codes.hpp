// The table of every error `code` the API answers, with its HTTP status and meaning: the
// OpenAPI document's Error schema lists these codes as its enum (api/openapi_schemas.cpp), so a
// code thrown anywhere but missing here fails the contract test's validation of real answers,
// and docs/service.md's error list is this table. Constant data; thread-safe.
#pragma once

#include <string>
#include <vector>

namespace repose::api {

struct ErrorCode {
  const char* code;
  int status;
  const char* meaning;
};

const std::vector<ErrorCode>& error_codes();
std::vector<std::string> error_code_names();  // in the table's order

}  // namespace repose::api
