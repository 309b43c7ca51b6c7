// JSON <-> DrumSpec: the one parser of simulation specs, shared by `repose run SPEC.json` and
// POST /v1/jobs, so both accept and reject exactly the same documents. Field names carry their
// unit (`drum_diameter_m`, `rpm`); every numeric field has an explicit allowed range, from the
// engine's field table (engine::spec_fields()).
// Stateless functions; safe to call from any thread.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "engine/drum/spec.hpp"

namespace repose::api {

// A rejected spec: which field, and why (the message names the allowed range or values).
struct SpecError {
  std::string field;
  std::string message;
  bool out_of_range = false;   // true: a well-typed value outside its range (HTTP 422); else 400
  bool unknown_field = false;  // true: a key the spec does not have (HTTP 400 unknown_field)
  bool missing = false;        // true: "preset" is absent (HTTP 400 bad_request, listing them)
};

// Builds a spec from a JSON object: "preset" (one of engine::preset_names()) selects the base,
// then every other key overrides one DrumSpec field. The preset is required unless the document
// is a resolved spec (spec_to_json's, every field set). Unknown keys are rejected. Keys
// listed in `ignored` (e.g. "force" for the job API) are skipped. (A job's document stored
// before "preset" was required takes its job row's: server/job_result.hpp.)
std::optional<SpecError> spec_from_json(const nlohmann::json& body, engine::DrumSpec* out,
                                        std::initializer_list<const char*> ignored = {});

// DrumSpec::validate() (every range and invariant of an already built spec, what the CLI flags
// produce too) as a SpecError: a broken invariant is out_of_range (HTTP 422).
std::optional<SpecError> validate_spec(const engine::DrumSpec& spec);

// The full resolved spec, every field, including the contact law's name and version, so a
// stored result says exactly what produced it. Infinite friction is written as the string "inf".
// Only the stopping fields of the spec's mode appear (fixed: duration_s, stats_from_s; auto:
// steady_window_s, steady_window_turns, max_duration_s, steady_sem_deg, spin_up_s).
nlohmann::json spec_to_json(const engine::DrumSpec& spec);

// JSON Schemas generated from the field table spec_from_json checks (types, ranges, open lower
// bounds, "inf" walls, enums): the spec document a client posts, and what spec_to_json writes.
nlohmann::json spec_json_schema();
nlohmann::json resolved_spec_json_schema();

// Canonical hash of a resolved spec (hex), for de-duplicating identical jobs.
std::string spec_hash(const engine::DrumSpec& spec);

// The warm-start branch of a spec: the hash of the spec with its friction, speed and stopping
// fields at their defaults. A flow left by a run of one spec can be rotated on under any other
// spec of its branch.
std::string branch_key(const engine::DrumSpec& spec);

}  // namespace repose::api
