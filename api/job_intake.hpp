// What turns a posted spec document into a job to queue, for POST /v1/jobs and POST /v1/sweeps
// alike: the spec's validation as the API's error format, the per-job cost limit, and the
// `force` flag that queues a spec again although an identical one exists, and the `warm_start`
// flag that lets a job rotate on from a neighbour's flowing state.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "api/error.hpp"
#include "api/param_doc.hpp"
#include "service/jobs.hpp"
#include "spec/spec_json.hpp"

namespace repose::api {

const ParamDoc& force_field();
const ParamDoc& warm_start_field();

// A rejected spec as the API's error: `where` prefixes the field ("base.", "point 3: ").
ApiError spec_error(const spec::SpecError& e, const std::string& where);

// Validates one spec document (without the flags) and turns it into a job to insert; a spec whose
// worst-case cost exceeds max_particle_steps is refused (service::check_cost: 422 too_costly).
service::NewJob new_job(const nlohmann::json& doc, double max_particle_steps,
                        const std::string& where = {});

// Takes the boolean `flag` (force_field(), warm_start_field()) out of the body (400 unless a
// boolean); its default when absent.
bool take_flag(nlohmann::json* body, const ParamDoc& flag);

}  // namespace repose::api
