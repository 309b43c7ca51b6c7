// Why a use case of service/ refused a request: a kind (what the adapter maps to a status and an
// error code: api/service_error.hpp for HTTP), a message in words and the field it concerns
// (empty when none). Thrown by the use cases; a plain value, thread-safe to copy.
#pragma once

#include <stdexcept>
#include <string>

namespace repose::service {

enum class ErrorKind {
  kMalformed,      // the input is not of the form asked for (a missing field, a wrong type)
  kUnknownField,   // a field the input may not have
  kInvalidSpec,    // a job spec field of the wrong type
  kOutOfRange,     // a value outside its documented range, or an unknown choice
  kTooCostly,      // a job whose worst-case cost exceeds the server's limit
  kNotPhysical,    // a point where the model's answer is not physical (e.g. AoR outside 0..90)
  kMissingPreset,  // no preset named where one is required
  kNotFound,       // no such job, sweep, result, dataset or model version
  kConflict,       // the request contradicts the state (e.g. cancel a finished job)
  kNoEffect,       // the closed loop has nothing to adopt (no effect, no better refit)
  kCancelled,      // stopped before it finished (its client went away, the server is stopping)
  kKeyReused,      // an idempotency key sent again with another request than its first
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string message, std::string field = {})
      : std::runtime_error(message),
        kind_(kind),
        message_(std::move(message)),
        field_(std::move(field)) {}
  ErrorKind kind() const { return kind_; }
  const std::string& message() const { return message_; }
  const std::string& field() const { return field_; }

 private:
  ErrorKind kind_;
  std::string message_;
  std::string field_;
};

}  // namespace repose::service
