#include "engine/drum/rotate.hpp"

#include <algorithm>
#include <cmath>

#include "engine/drum/progress.hpp"
#include "engine/drum/setup.hpp"

namespace repose::engine {
namespace {

// Hands the system's particles to control.on_snapshot every snapshot_interval_s, if asked to.
class Snapshots {
 public:
  Snapshots(const RunControl& control, double dt) : control_(control), dt_(dt) {}
  void offer(const DemSystem& sys) {
    if (!control_.on_snapshot || control_.snapshot_interval_s <= 0.0) return;
    if (sys.time() - last_t_ < control_.snapshot_interval_s - 0.5 * dt_) return;
    last_t_ = sys.time();
    ParticleSnapshot snap;
    snap.time_s = sys.time();
    snap.position_m = &sys.particles().x;
    snap.velocity_m_s = &sys.particles().v;
    snap.angular_velocity_rad_s = &sys.particles().w;
    snap.radius_m = &sys.particles().r;
    control_.on_snapshot(snap);
  }

 private:
  const RunControl& control_;
  double dt_;
  double last_t_ = -1e300;
};

}  // namespace

double current_aor_deg(const DemSystem& sys, const DrumSpec& spec) {
  const Vec3 gravity{0, 0, -spec.gravity_m_s2};
  return aor_from_centre_of_mass(sys.centre_of_mass(), gravity) * 180.0 / M_PI;
}

RotationResult rotate_bed(const DrumSpec& spec, const SettledBed& bed, const SizeDistribution& psd,
                          double dt, const RunControl& control) {
  RotationResult res;
  DemSystem sys = control.flow_start != nullptr
                      ? rotating_system(spec, *control.flow_start, psd, dt, control.threads)
                      : rotating_system(spec, bed, psd, dt, control.threads);
  const int steps_per_sample = static_cast<int>(std::llround(spec.sample_interval_s / dt));
  const double t_end = spec.mode == AorMode::kFixed ? spec.duration_s : spec.max_duration_s;
  const int samples_max = static_cast<int>(std::llround(t_end / spec.sample_interval_s));
  const int window = std::max(2, static_cast<int>(std::llround(1.0 / spec.sample_interval_s)));
  const double earliest_s = spec.steady_window_earliest_s(control.flow_start != nullptr);
  ProgressReporter progress(control, "rotate", sys.particles().size());
  Snapshots snapshots(control, dt);
  double fraction = 0.0;  // reported progress; never goes back
  auto finish = [&](RunStatus status) {
    res.status = status;
    res.steps = sys.steps();
    res.sim_time_s = sys.time();
    res.wall_time_s = progress.wall_s();
    return res;
  };
  snapshots.offer(sys);
  for (int sample = 1; sample <= samples_max; ++sample) {
    for (int k = 0; k < steps_per_sample; ++k) {
      sys.step();
      if ((k & 63) != 63) continue;
      if (control.cancelled()) return finish(RunStatus::kCancelled);
      if (progress.due()) {
        const double t_expected = expected_rotation_end(spec, res.steady, sys.time(), earliest_s);
        fraction = std::max(fraction, std::min(1.0, sys.time() / t_expected));
        RunProgress p;
        p.fraction = fraction;
        p.current_aor_deg = res.aor_deg.empty() ? 0.0 : res.aor_deg.back();
        p.steady = res.steady.steady && res.steady.to_s - res.steady.from_s >= 1.0;
        p.steady_from_s = res.steady.from_s;
        p.t_s = &res.t_s;
        p.aor_deg = &res.aor_deg;
        progress.send(p, sys.time(), t_expected - sys.time(), sys.steps());
      }
    }
    if (!sys.healthy()) {
      res.error = "unstable at t = " + std::to_string(sys.time()) +
                  " s: a non-finite state or a particle left the drum";
      return finish(RunStatus::kUnstable);
    }
    res.t_s.push_back(sample * spec.sample_interval_s);
    res.aor_deg.push_back(current_aor_deg(sys, spec));
    snapshots.offer(sys);
    res.steady = find_steady(res.t_s, res.aor_deg, window);
    if (spec.mode == AorMode::kAuto) {
      res.steady = shed_spin_up(res.t_s, res.aor_deg, res.steady, earliest_s);
      res.steady = trim_drift(res.t_s, res.aor_deg, res.steady, window);
    }
    if (steady_target_met(spec, res.steady)) break;
  }
  res.final_state = sys.state();
  return finish(RunStatus::kDone);
}

}  // namespace repose::engine
