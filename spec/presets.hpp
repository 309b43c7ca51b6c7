// The presets (fidelities: paper, quick, coarse, tiny; engine::preset_spec holds their values)
// as a request sees them: which preset a request gets when it names none, and what each one
// costs, which the refusal of a run without a preset lists. Stateless; thread-safe.
#pragma once

#include <string>
#include <vector>

namespace repose::spec {

// What a request names a preset for.
enum class PresetUse {
  kJob,    // a job or sweep to run: no default, the request must name one (minutes to hours of
           // CPU hang on it, so a job never silently gets one)
  kModel,  // predictions, model versions, diagnosis, extension: default paper (the paper's fit)
};

// The preset of a request that names none: "paper" for kModel, nullptr for kJob (required).
const char* default_preset(PresetUse use);

// Every preset with its cost at its own defaults, e.g. "tiny (0.08 m drum, about 229 particles,
// at most 3.5e+07 particle-steps: about 4 s on one core at 1e7 particle-steps/s)", joined by
// "; ". The particle count is engine::estimated_particles, the steps engine::max_particle_steps
// (the longest settle and rotation the preset allows; a run that turns steady stops sooner).
std::string preset_costs_text();

// "one of paper, quick, coarse, tiny" (engine::preset_names()).
std::string preset_choice_text();

// Why a job or sweep that names no preset is refused: "missing field `field`: a job names the
// fidelity it runs at, one of " and preset_costs_text().
std::string missing_preset_message(const std::string& field);

}  // namespace repose::spec
