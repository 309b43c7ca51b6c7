// How a caller controls and follows a drum run (settle_bed, run_drum): threads, cancellation,
// progress reports and particle snapshots, and the run's outcome status. RunControl is read by
// the run's thread only; its callbacks are called on that thread.
#pragma once

#include <atomic>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "engine/drum/flow_state.hpp"
#include "engine/drum/settled_bed.hpp"
#include "engine/vec3.hpp"
#include "names/enum_names.hpp"

namespace repose::engine {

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
  // Rotate phase: the AoR series sampled so far (valid during the callback only), else null.
  const std::vector<double>* t_s = nullptr;
  const std::vector<double>* aor_deg = nullptr;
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
  // Warm start: rotate on from this flowing state instead of a bed at rest (its fill_key must
  // match; settled_bed is then not used).
  const FlowState* flow_start = nullptr;

  bool cancelled() const { return cancel != nullptr && cancel->load(); }
};

// kInvalid: the spec cannot be run as given (its PSD table is malformed, it needs more than
// max_particles, or its particles do not fit); the run's `error` says which.
enum class RunStatus { kDone, kCancelled, kUnstable, kInvalid };

// The words a run's result document and the CLI write the statuses as.
inline constexpr names::EnumName<RunStatus> kRunStatusNames[] = {
    {RunStatus::kDone, "done"},
    {RunStatus::kCancelled, "cancelled"},
    {RunStatus::kUnstable, "unstable"},
    {RunStatus::kInvalid, "invalid"}};
static_assert(names::is_dense(kRunStatusNames));
constexpr std::span<const names::EnumName<RunStatus>> enum_names(RunStatus) {
  return kRunStatusNames;
}

}  // namespace repose::engine
