// Timing of the DEM inner loop on a rotating drum: warm up from a settled bed until it flows,
// then time `steps` steps. Wall-clock measurement only; no I/O. Thread-compatible.
#pragma once

#include <cstdint>

#include "engine/drum/settled_bed.hpp"
#include "engine/drum/spec.hpp"

namespace repose::engine {

struct BenchResult {
  std::int64_t n_particles = 0;
  std::int64_t warmup_steps = 0;
  std::int64_t steps = 0;
  double dt_s = 0.0;
  int threads = 1;
  double wall_time_s = 0.0;  // the timed steps only
  double particle_steps_per_s = 0.0;
  std::int64_t rebuilds = 0;        // neighbour-list rebuilds during the timed steps
  std::int64_t neighbor_pairs = 0;  // at the end
  std::int64_t contacts = 0;        // particle-particle contacts at the end
  double aor_deg = 0.0;             // at the end, to show the bed flows
};

BenchResult bench_drum(const DrumSpec& spec, const SettledBed& bed, std::int64_t warmup_steps,
                       std::int64_t steps, int threads);

}  // namespace repose::engine
