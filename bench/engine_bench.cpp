// Google Benchmark of the DEM inner loop: one contact through the three sub-models, and whole
// steps of a settled tiny drum. Reports particle-steps per second as a counter.
#include <benchmark/benchmark.h>

#include "engine/contact/laws.hpp"
#include "engine/drum/fill.hpp"
#include "engine/drum/settle.hpp"
#include "engine/drum/setup.hpp"
#include "engine/drum/time_step.hpp"

namespace {

using namespace repose::engine;

void BM_MindlinAndRolling(benchmark::State& state) {
  ContactParams p;
  p.e_star = 1.325e6;
  p.g_star = 4e5;
  p.gamma_n = damping_ratio_from_restitution(0.5);
  p.mu_s = 0.8;
  p.mu_r = 0.35;
  ContactHistory h;
  const Vec3 n{0.0, 0.6, 0.8};
  double u = 1e-3;
  for (auto _ : state) {
    const double s = std::sqrt(1e-3 * 1e-5);
    const double ms_root = std::sqrt(1e-6 * s);
    const double fn = hertz_normal_force(p, s, 1e-5, ms_root, u);
    const double kt0 = mindlin_stiffness(p, s);
    Vec3 ft =
        mindlin_tangential_force(p, kt0, std::fabs(fn), ms_root, n, Vec3{u, 0, 0}, 2.4e-5, h.xi);
    Vec3 tr = rolling_torque(p, kt0, std::fabs(fn), 1e-3, n, Vec3{0, 0, u}, 2.4e-5, h.xi_r);
    benchmark::DoNotOptimize(ft);
    benchmark::DoNotOptimize(tr);
    u = -u;
  }
}
BENCHMARK(BM_MindlinAndRolling);

void BM_TinyDrumStep(benchmark::State& state) {
  static const SettledBed bed = [] {
    DrumSpec spec;
    preset_spec("tiny", &spec);
    return settle_bed(spec, RunControl{}).bed;
  }();
  DrumSpec spec;
  preset_spec("tiny", &spec);
  const SizeDistribution psd = *spec_psd(spec);
  DemSystem sys =
      rotating_system(spec, bed, psd, run_time_step(spec, psd), static_cast<int>(state.range(0)));
  for (auto _ : state) sys.step();
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(bed.radius_m.size()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TinyDrumStep)->Arg(1)->Arg(2);

}  // namespace

BENCHMARK_MAIN();
