#include "api/service_error.hpp"

#include "api/presets.hpp"

namespace repose::api {

ApiError api_error(const service::Error& e) {
  using service::ErrorKind;
  switch (e.kind()) {
    case ErrorKind::kMalformed:
      return ApiError(400, "bad_request", e.message(), e.field());
    case ErrorKind::kUnknownField:
      return ApiError(400, "unknown_field", e.message(), e.field());
    case ErrorKind::kInvalidSpec:
      return ApiError(400, "invalid_spec", e.message(), e.field());
    case ErrorKind::kKeyReused:
      return ApiError(422, "idempotency_key_reused", e.message(), e.field());
    case ErrorKind::kOutOfRange:
      return ApiError(422, "out_of_range", e.message(), e.field());
    case ErrorKind::kTooCostly:
      return ApiError(422, "too_costly", e.message(), e.field());
    case ErrorKind::kNotPhysical:
      return ApiError(422, "not_physical", e.message(), e.field());
    case ErrorKind::kMissingPreset:
      return missing_preset(e.field());
    case ErrorKind::kNotFound:
      return ApiError(404, "not_found", e.message(), e.field());
    case ErrorKind::kConflict:
      return ApiError(409, "conflict", e.message(), e.field());
    case ErrorKind::kNoEffect:
      return ApiError(422, "no_effect", e.message(), e.field());
    case ErrorKind::kCancelled:
      return ApiError(503, "cancelled", e.message(), e.field());
  }
  return ApiError(500, "internal", e.message(), e.field());
}

}  // namespace repose::api
