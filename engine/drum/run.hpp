// The rotating-drum scenario end to end: settle a bed (or reuse one), rotate it, sample the AoR
// and report its steady-state statistics. Pure computation: no files, no clocks but
// std::chrono::steady_clock for progress and timing. One call runs on the calling thread plus
// `threads` OpenMP threads; different calls may run concurrently on different threads.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/drum/control.hpp"
#include "engine/drum/settled_bed.hpp"
#include "engine/drum/spec.hpp"
#include "engine/drum/statistics.hpp"

namespace repose::engine {

struct DrumResult {
  RunStatus status = RunStatus::kDone;
  std::string error;  // why, when kUnstable or kInvalid
  AorStats aor;
  std::vector<double> t_s;  // AoR series, rotation time
  std::vector<double> aor_deg;
  std::int64_t n_particles = 0;
  std::int64_t steps = 0;         // rotation steps
  std::int64_t settle_steps = 0;  // 0 when the bed came from RunControl::settled_bed
  double dt_s = 0.0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;  // rotation only
  double settle_wall_time_s = 0.0;
  double particle_steps_per_s = 0.0;
  double bulk_density_kg_m3 = 0.0;          // measured on the settled bed
  double fill_fraction = 0.0;               // realised bulk fill of the settled bed
  double psd_d10_d50_d90_m[3] = {0, 0, 0};  // realised, volume based
  double particle_density_kg_m3 = 0.0;
  SettledBed bed;           // the bed this run started from (for caching; empty after a warm start)
  bool warm_start = false;  // began from control.flow_start; the bed numbers describe that state
  FlowState flow_end;       // the flowing state the rotation ended in (kDone), for warm starts
};

// The whole run: settle (or reuse control.settled_bed), rotate, measure. With
// control.flow_start: no settling; rotate on from that flowing state, measure.
DrumResult run_drum(const DrumSpec& spec, const RunControl& control);

}  // namespace repose::engine
