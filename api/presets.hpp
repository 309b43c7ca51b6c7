// The presets (fidelities: paper, quick, coarse, tiny) at the API's edge: the one table of which
// preset a request gets when it names none, the one builder of a preset parameter (whose values
// list is checked by the query and body readers, api/query.hpp, like every other enum), and what
// each preset costs, which the refusal of a job without a preset lists. Stateless; thread-safe.
#pragma once

#include <optional>
#include <string>

#include "api/error.hpp"
#include "api/param_doc.hpp"

namespace repose::api {

// What a request names a preset for.
enum class PresetUse {
  kJob,    // a job or sweep to run: no default, the request must name one (minutes to hours of
           // CPU hang on it, so a job never silently gets one)
  kModel,  // predictions, model versions, diagnosis, extension: default paper (the paper's fit)
};

// The preset of a request that names none: "paper" for kModel, nullptr for kJob (required).
const char* default_preset(PresetUse use);

// A `preset` query parameter or body field: `description`, engine::preset_names() as its values,
// and the default of `use` (none: a filter, or a required field).
ParamDoc preset_param_doc(std::string description, std::optional<PresetUse> use,
                          bool required = false);

// Every preset with its cost at its own defaults, e.g. "tiny (0.08 m drum, about 229 particles,
// at most 3.5e+07 particle-steps: about 4 s on one core at 1e7 particle-steps/s)", joined by
// "; ". The particle count is engine::estimated_particles, the steps engine::max_particle_steps
// (the longest settle and rotation the preset allows; a run that turns steady stops sooner).
std::string preset_costs_text();

// The refusal of a job or sweep that names no preset: 400 bad_request naming `field`, listing
// every preset with its cost.
ApiError missing_preset(const std::string& field);

}  // namespace repose::api
