// JSON <-> DrumSpec: the one parser of simulation specs, shared by `repose run SPEC.json`, POST
// /v1/jobs and the executors reading a stored job, so all accept and reject exactly the same
// documents. Field names carry their unit (`drum_diameter_m`, `rpm`); every numeric field has an
// explicit allowed range, from the engine's field table (engine::spec_fields()). The JSON Schemas
// of these documents are HTTP documentation: api/spec_schema.hpp.
// Stateless functions; safe to call from any thread.
#pragma once

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "engine/drum/spec.hpp"

namespace repose::spec {

// A rejected spec: which field, and why (the message names the allowed range or values).
struct SpecError {
  std::string field;
  std::string message;
  bool out_of_range = false;   // true: a well-typed value outside its range (HTTP 422); else 400
  bool unknown_field = false;  // true: a key the spec does not have (HTTP 400 unknown_field)
  bool missing = false;        // true: "preset" is absent (HTTP 400 bad_request, listing them)
};

// Builds a spec from a JSON object: "preset" (paper, quick, coarse or tiny: engine::preset_names())
// selects the base, then every other key overrides one DrumSpec field. The preset is required
// unless the document is a resolved spec (spec_to_json's, every field set). Unknown keys are
// rejected. Keys listed in `ignored` (e.g. "force" for the job API) are skipped.
std::optional<SpecError> spec_from_json(const nlohmann::json& body, engine::DrumSpec* out,
                                        std::initializer_list<const char*> ignored = {});

// DrumSpec::validate() (every range and invariant of an already built spec, what the CLI flags
// produce too) as a SpecError: a broken invariant is out_of_range (HTTP 422).
std::optional<SpecError> validate_spec(const engine::DrumSpec& spec);

// The full resolved spec, every field, including the contact law's name and version, so a
// stored result says exactly what produced it. Infinite friction is written as the string "inf".
// Only the stopping fields of the spec's mode appear (fixed_stopping_fields() or
// auto_stopping_fields()).
nlohmann::json spec_to_json(const engine::DrumSpec& spec);

// The words of the enum fields, in the order of their engine enums: "fixed", "auto" (AorMode);
// "literal", "physical" (ModulusConvention).
const std::vector<std::string>& mode_names();
const std::vector<std::string>& convention_names();

// The stopping fields only one mode reads: fixed (duration_s, stats_from_s) and auto
// (steady_window_s, steady_window_turns, max_duration_s, steady_sem_deg, spin_up_s).
const std::set<std::string>& fixed_stopping_fields();
const std::set<std::string>& auto_stopping_fields();

// A field written as a JSON number (kNumber, kFriction; a friction may also be "inf").
bool is_real(const engine::SpecField& f);

}  // namespace repose::spec
