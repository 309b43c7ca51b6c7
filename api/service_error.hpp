// The one mapping from a use case's refusal (service::Error) to the API's error format: its kind
// to a status and an error code (malformed 400 bad_request, unknown field 400 unknown_field,
// invalid spec 400 invalid_spec, out of range 422 out_of_range, too costly 422 too_costly, not
// physical 422 not_physical, missing preset 400 listing the presets, not found 404, conflict
// 409, nothing to adopt 422 no_effect, cancelled 503, a reused idempotency key 422
// idempotency_key_reused).
// The router applies it to whatever a handler lets through. Stateless; thread-safe.
#pragma once

#include "api/error.hpp"
#include "service/error.hpp"

namespace repose::api {

ApiError api_error(const service::Error& e);

}  // namespace repose::api
