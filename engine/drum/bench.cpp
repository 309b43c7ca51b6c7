#include "engine/drum/bench.hpp"

#include <chrono>
#include <optional>

#include "engine/drum/fill.hpp"
#include "engine/drum/progress.hpp"
#include "engine/drum/rotate.hpp"
#include "engine/drum/setup.hpp"
#include "engine/drum/time_step.hpp"

namespace repose::engine {

BenchResult bench_drum(const DrumSpec& spec, const SettledBed& bed, std::int64_t warmup_steps,
                       std::int64_t steps, int threads) {
  BenchResult out;
  const std::optional<SizeDistribution> psd = spec_psd(spec);
  if (!psd) return out;
  const double dt = run_time_step(spec, *psd);
  DemSystem sys = rotating_system(spec, bed, *psd, dt, threads);
  for (std::int64_t s = 0; s < warmup_steps; ++s) sys.step();
  const std::int64_t rebuilds0 = sys.rebuilds();
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t s = 0; s < steps; ++s) sys.step();
  out.wall_time_s = seconds_since(t0);
  out.n_particles = static_cast<std::int64_t>(bed.radius_m.size());
  out.warmup_steps = warmup_steps;
  out.steps = steps;
  out.dt_s = dt;
  out.threads = threads;
  out.particle_steps_per_s =
      out.wall_time_s > 0.0 ? static_cast<double>(out.n_particles) * steps / out.wall_time_s : 0.0;
  out.rebuilds = sys.rebuilds() - rebuilds0;
  out.neighbor_pairs = static_cast<std::int64_t>(sys.neighbor_pairs());
  out.contacts = static_cast<std::int64_t>(sys.contact_count());
  out.aor_deg = current_aor_deg(sys, spec);
  return out;
}

}  // namespace repose::engine
