// The flags and fields a job's or sweep's body carries besides its spec, as POST /v1/jobs and
// POST /v1/sweeps read them and the OpenAPI document lists them: `force` (queue a spec again
// although an identical one exists), `warm_start` (rotate on from a neighbour's flowing state) and
// `label` (a campaign's name, a stored name as api/query.hpp's checked_label). The spec itself becomes a job in
// service/job_intake.hpp. Also the Idempotency-Key header of both posts. Static data and pure
// functions; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "api/http_types.hpp"
#include "api/param_doc.hpp"
#include "service/jobs.hpp"

namespace repose::api {

const ParamDoc& force_field();
const ParamDoc& warm_start_field();
const ParamDoc& label_field();

// Takes the boolean `flag` (force_field(), warm_start_field()) out of the body (400 unless a
// boolean); its default when absent.
bool take_flag(nlohmann::json* body, const ParamDoc& flag);

// Takes `label` out of the body: "" when absent, 400 unless a string, 422 unless it is a stored
// name (checked_label).
std::string take_label(nlohmann::json* body);

// The Idempotency-Key header's rule, and the key of a post creating `scope` ("jobs", "sweeps")
// with its request (`body` as posted, canonical JSON); none without the header. 400 bad_request
// (field Idempotency-Key) unless 1-128 characters of visible ASCII.
inline constexpr std::size_t kMaxIdempotencyKeyChars = 128;
std::optional<service::IdempotencyKey> idempotency_key(const Request& request,
                                                       const std::string& scope,
                                                       const nlohmann::json& body);
// What the OpenAPI document says of the header: in a route's description, and as its parameter.
const std::string& idempotency_key_doc();
const ParamDoc& idempotency_key_header();

}  // namespace repose::api
