#include "engine/drum/progress.hpp"

#include <algorithm>

namespace repose::engine {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double expected_rotation_end(const DrumSpec& spec, const SteadyState& steady, double now_s,
                             double earliest_s) {
  if (spec.mode == AorMode::kFixed) return spec.duration_s;
  const double start = std::max(earliest_s, steady.steady ? steady.from_s : now_s);
  double end = start + spec.steady_window_needed_s();
  if (steady.steady && spec.steady_sem_deg > 0.0 && steady.sem > spec.steady_sem_deg) {
    // The standard error falls as 1/sqrt(length): the window this target needs.
    const double ratio = steady.sem / spec.steady_sem_deg;
    end = std::max(end, steady.from_s + (steady.to_s - steady.from_s) * ratio * ratio);
  }
  return std::min(spec.max_duration_s, std::max(now_s, end));
}

ProgressReporter::ProgressReporter(const RunControl& control, const char* phase,
                                   std::size_t particles)
    : control_(control),
      phase_(phase),
      particles_(static_cast<double>(particles)),
      t0_(std::chrono::steady_clock::now()),
      last_(t0_) {}

bool ProgressReporter::due() {
  if (!control_.on_progress || seconds_since(last_) < control_.progress_interval_wall_s)
    return false;
  last_ = std::chrono::steady_clock::now();
  return true;
}

void ProgressReporter::send(RunProgress p, double sim_time_s, double sim_left_s,
                            std::int64_t steps) const {
  const double wall = wall_s();
  p.phase = phase_;
  p.sim_time_s = sim_time_s;
  // Wall seconds per simulated second, measured on this phase so far.
  p.eta_s = sim_time_s > 0.0 ? sim_left_s * wall / sim_time_s : 0.0;
  p.particle_steps_per_s = static_cast<double>(steps) * particles_ / wall;
  control_.on_progress(p);
}

}  // namespace repose::engine
