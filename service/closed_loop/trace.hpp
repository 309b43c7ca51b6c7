// Physical tracing of a candidate effect with the engine: drum runs that vary one simulable
// quantity (end-wall friction, fill fraction, drum length or diameter, particle scale) around the
// measured conditions (same Froude numbers, mean mu_s and mu_r), a fit of the effect's size to
// the simulated AoR with the model fitter, and the measured figures with that simulated effect
// added to the baseline (its coefficient not refit to the measurements). End-wall friction acts
// through the walls' share of the bed, so its term is (1 + k end_wall_mu_s / drum_length_m) and
// a short simulated drum sizes it for the measured one; the others are (1 + k (x - x_ref)).
// Runs one drum at a time on the calling thread plus RunControl::threads; thread-safe.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/drum/control.hpp"
#include "engine/drum/spec.hpp"
#include "model/diagnosis.hpp"

namespace repose::service {

// The variables the engine can vary, as measurement column names.
const std::vector<std::string>& simulable_variables();
bool is_simulable(const std::string& variable);

struct SimulationPlan {
  std::string variable;                  // one of simulable_variables()
  std::vector<double> values;            // empty: reference value and the plant value (see below)
  std::optional<double> plant_value;     // the measured drum's value when it is not a column
  std::string preset = "quick";          // engine preset the runs start from
  std::optional<engine::DrumSpec> spec;  // start from this instead (preset is then a label)
  std::size_t max_speeds = 4;            // at most this many of the measured speeds (spread out)
  int repeats = 1;                       // runs per (value, speed), different fill seeds
  std::uint64_t seed = 1;
};

struct SimulatedRun {
  double value = 0.0;  // the varied quantity
  double froude = 0.0;
  double rpm = 0.0;  // in the simulated drum
  double aor_deg = 0.0;
  double aor_sd_deg = 0.0;
  bool steady = false;
  double wall_time_s = 0.0;
  std::int64_t n_particles = 0;
};

struct SimulatedEffect {
  std::string variable;
  std::string preset;
  std::vector<SimulatedRun> runs;
  model::Term term;  // its coefficient fitted to the runs
  double coefficient = 0.0;
  double coefficient_stderr = 0.0;
  double plant_value = 0.0;      // the measured drum's value of the variable
  double relative_effect = 0.0;  // term - 1 at the measured drum (e.g. 0.012 = +1.2 %)
  double relative_effect_stderr = 0.0;
  model::FixedExtension measured;  // the baseline with the simulated term on the measurements
};

// Builds the runs' specs, runs them (progress through `control`; a settled bed is reused for
// every speed of one value), fits and applies the effect.
// Throws std::invalid_argument for an unknown variable or preset, a missing plant value, or
// fewer than two distinct values; std::runtime_error when a run is cancelled or unstable.
SimulatedEffect simulate_effect(const model::MeasurementSet& set, const model::Baseline& baseline,
                                const SimulationPlan& plan, const engine::RunControl& control,
                                const model::DiagnosisOptions& options = {});

}  // namespace repose::service
