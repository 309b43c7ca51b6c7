// Job intake, for POST /v1/jobs, POST /v1/sweeps and restored results alike: a posted spec
// document turned into a job to queue (its validation as typed refusals, service/error.hpp, and
// the per-job cost check). Stateless; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "service/error.hpp"
#include "service/jobs.hpp"
#include "spec/spec_json.hpp"

namespace repose::service {

// A rejected spec as a refusal: missing preset, unknown field, out of range or invalid spec,
// `where` ("base.", "point 3: ") prefixing the field and the message.
Error spec_refusal(const spec::SpecError& e, const std::string& where);

// Validates one spec document (without the API's flags) and turns it into a job to insert; a
// document without `preset` is refused (kMissingPreset), a spec whose worst-case cost exceeds
// max_particle_steps too (check_cost: kTooCostly).
NewJob new_job(const nlohmann::json& doc, double max_particle_steps,
               const std::string& where = {});

}  // namespace repose::service
