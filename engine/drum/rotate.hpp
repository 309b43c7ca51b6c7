// Rotation: turn the drum holding a settled bed and sample the AoR every sample_interval_s,
// until duration_s (fixed mode), a complete steady window or max_duration_s (auto mode), a cancel
// or an unstable state. Times in s, angles in deg. Runs on the calling thread plus
// control.threads OpenMP threads; different calls may run concurrently.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/dem_system.hpp"
#include "engine/drum/control.hpp"
#include "engine/drum/settled_bed.hpp"
#include "engine/drum/spec.hpp"
#include "engine/drum/statistics.hpp"
#include "engine/psd.hpp"

namespace repose::engine {

struct RotationResult {
  RunStatus status = RunStatus::kDone;  // kDone, kCancelled or kUnstable
  std::string error;                    // why, when kUnstable
  std::vector<double> t_s;              // AoR series, rotation time
  std::vector<double> aor_deg;
  SteadyState steady;    // of the series as it ended
  DemState final_state;  // where the rotation ended (kDone only), for a warm start
  std::int64_t steps = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
};

// The AoR of the system's particles now [deg], gravity along -z.
double current_aor_deg(const DemSystem& sys, const DrumSpec& spec);

// Rotates `bed` in the drum of spec (psd: spec_psd(spec); dt: run_time_step), or, when
// control.flow_start is set, carries on from that flowing state instead (bed unused).
RotationResult rotate_bed(const DrumSpec& spec, const SettledBed& bed, const SizeDistribution& psd,
                          double dt, const RunControl& control);

}  // namespace repose::engine
