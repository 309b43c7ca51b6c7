// The rotating-drum scenario: fill and settle a bed, rotate it, sample the AoR every
// sample_interval_s and find its steady state. Pure computation: no files, no clocks but
// std::chrono::steady_clock for progress and timing. One call runs on the calling thread plus
// `threads` OpenMP threads; different calls may run concurrently on different threads.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/drum_spec.hpp"
#include "engine/vec3.hpp"

namespace repose::engine {

// A settled bed at rest: depends only on the fill inputs (fill_key) and can be reused for any
// friction and speed. Positions in m, radii in m.
struct SettledBed {
  std::string fill_key;
  std::vector<Vec3> position_m;
  std::vector<double> radius_m;
  double particle_density_kg_m3 = 0.0;
  double settle_time_s = 0.0;
  std::int64_t settle_steps = 0;
  double final_energy_ratio = 0.0;  // translational E_kin / E_elastic when settling stopped
  bool settled = false;             // the ratio fell below settle_energy_ratio (else settle_max_s)
};

// Hash (hex) of every spec field that shapes the settled bed; equal keys give equal beds.
std::string fill_key(const DrumSpec& spec);

// Where a run stands; handed to RunControl::on_progress.
struct RunProgress {
  std::string phase;        // "fill", "settle" or "rotate"
  double sim_time_s = 0.0;  // time since rotation started (settle: since insertion)
  double fraction = 0.0;    // 0..1 of the whole run (an upper-bound estimate in auto mode)
  double eta_s = 0.0;       // wall seconds left, estimated
  double current_aor_deg = 0.0;
  bool steady = false;         // the steady-state test holds now
  double steady_from_s = 0.0;  // onset of the current steady stretch, when steady
  double particle_steps_per_s = 0.0;
};

// One particle snapshot for visualisation (called at RunControl::snapshot_interval_s).
struct ParticleSnapshot {
  double time_s = 0.0;
  const std::vector<Vec3>* position_m = nullptr;
  const std::vector<Vec3>* velocity_m_s = nullptr;
  const std::vector<Vec3>* angular_velocity_rad_s = nullptr;
  const std::vector<double>* radius_m = nullptr;
};

struct RunControl {
  int threads = 1;
  const std::atomic<bool>* cancel = nullptr;  // checked every few steps; stop within ~0.1 s
  std::function<void(const RunProgress&)> on_progress;
  double progress_interval_wall_s = 1.0;
  std::function<void(const ParticleSnapshot&)> on_snapshot;
  double snapshot_interval_s = 0.0;         // 0: no snapshots
  const SettledBed* settled_bed = nullptr;  // reuse this bed (its fill_key must match)
};

// kInvalid: the spec cannot be run as given (its PSD table is malformed, it needs more than
// max_particles, or its particles do not fit); `error` says which.
enum class RunStatus { kDone, kCancelled, kUnstable, kInvalid };

struct AorStats {
  double mean_deg = 0.0;
  double std_deg = 0.0;
  double from_s = 0.0;  // statistics window used
  double to_s = 0.0;
  bool steady = false;  // the steady-state rule held over the window
};

struct DrumResult {
  RunStatus status = RunStatus::kDone;
  std::string error;  // why, when kUnstable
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
  SettledBed bed;  // the bed this run started from (for caching)
};

// Expected particle count for spec (solid volume / mean particle volume); 0 if the PSD is invalid.
std::int64_t estimated_particles(const DrumSpec& spec);

// The time step the run will use [s]: dt_s if given, else dt_rayleigh_fraction x the Rayleigh
// time of the PSD's smallest radius, shortened so that sample_interval_s is a whole number of
// steps. 0 if the PSD is invalid.
double run_time_step(const DrumSpec& spec);

// Upper bound on the particle-steps a run of spec costs: estimated_particles x the steps of the
// longest settle (settle_max_s) and rotation (duration_s, or max_duration_s in auto mode) it may
// take. 0 if the PSD is invalid. Multiply by ~1e-7 s for the wall time on one core.
double max_particle_steps(const DrumSpec& spec);

// Fills and settles a bed for spec with the drum at rest (control.settled_bed is ignored).
struct SettleResult {
  RunStatus status = RunStatus::kDone;  // kDone, kCancelled, kUnstable or kInvalid
  std::string error;
  SettledBed bed;
  double wall_time_s = 0.0;
};
SettleResult settle_bed(const DrumSpec& spec, const RunControl& control);

// The whole run: settle (or reuse control.settled_bed), rotate, measure.
DrumResult run_drum(const DrumSpec& spec, const RunControl& control);

}  // namespace repose::engine
