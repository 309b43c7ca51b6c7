#include "spec/presets.hpp"

#include <cstdio>

#include "engine/drum/fill.hpp"
#include "engine/drum/spec.hpp"
#include "engine/drum/time_step.hpp"

namespace repose::spec {
namespace {

// The rate the cost estimates assume (engine/drum/time_step.hpp: ~1e-7 s per particle-step), as
// the message states it.
constexpr double kNominalParticleStepsPerS = 1e7;

std::string duration_text(double s) {
  char text[32];
  if (s < 120)
    std::snprintf(text, sizeof text, "%.0f s", s);
  else if (s < 7200)
    std::snprintf(text, sizeof text, "%.0f min", s / 60);
  else
    std::snprintf(text, sizeof text, "%.1f h", s / 3600);
  return text;
}

}  // namespace

const char* default_preset(PresetUse use) {
  switch (use) {
    case PresetUse::kJob:
      return nullptr;
    case PresetUse::kModel:
      return "paper";
  }
  return nullptr;
}

std::string preset_costs_text() {
  std::string out;
  for (const std::string& name : engine::preset_names()) {
    engine::DrumSpec spec;
    engine::preset_spec(name, &spec);
    const double steps = engine::max_particle_steps(spec);
    char text[224];
    std::snprintf(text, sizeof text,
                  "%s (%g m drum, about %lld particles, at most %.2g particle-steps: about %s "
                  "on one core at 1e7 particle-steps/s)",
                  name.c_str(), spec.drum_diameter_m,
                  static_cast<long long>(engine::estimated_particles(spec)), steps,
                  duration_text(steps / kNominalParticleStepsPerS).c_str());
    out += (out.empty() ? "" : "; ") + std::string(text);
  }
  return out;
}

std::string preset_choice_text() {
  std::string out = "one of ";
  const std::vector<std::string> names = engine::preset_names();
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

std::string missing_preset_message(const std::string& field) {
  return "missing field " + field + ": a job names the fidelity it runs at, one of " +
         preset_costs_text();
}

}  // namespace repose::spec
