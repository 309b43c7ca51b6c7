// The API's one error format, {"error":{"code","message","field"}}, and the exception handlers
// throw to produce it. Status codes: 400 malformed, 401 unauthorised, 404 unknown, 405 method,
// 409 conflict, 413 too large, 422 out of range.
#pragma once

#include <stdexcept>
#include <string>

#include "api/http_types.hpp"

namespace repose::api {

class ApiError : public std::runtime_error {
 public:
  ApiError(int status, std::string code, std::string message, std::string field = {})
      : std::runtime_error(message),
        status_(status),
        code_(std::move(code)),
        message_(std::move(message)),
        field_(std::move(field)) {}
  int status() const { return status_; }
  const std::string& code() const { return code_; }
  // The whole message: what() is a C string and ends at the first NUL a request's text put in it.
  const std::string& message() const { return message_; }
  const std::string& field() const { return field_; }

 private:
  int status_;
  std::string code_;
  std::string message_;
  std::string field_;
};

// The error body for a status, code, message and (optional) field.
Response error_response(int status, const std::string& code, const std::string& message,
                        const std::string& field = {});
inline Response error_response(const ApiError& e) {
  return error_response(e.status(), e.code(), e.message(), e.field());
}

}  // namespace repose::api
