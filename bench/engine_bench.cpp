// Google Benchmark of the DEM inner loop: one contact through the three sub-models, a full
// batch of pair contacts through the SIMD loop (the pair pass's contact maths, on its own), and
// whole steps of a settled tiny drum. Reports contacts or particle-steps per second as counters.
#include <benchmark/benchmark.h>

#include <random>

#include "engine/contact/batch.hpp"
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

// A full batch of touching pairs of the paper's sizes (radii 1.2-3.4 mm, overlaps up to 3 % of
// the contact distance) with the paper drum's particle-particle parameters, random velocities
// and spins; resolved again and again, so the springs settle into the mix of sticking and
// sliding the laws give them.
void BM_ContactBatch(benchmark::State& state) {
  DrumSpec spec;
  preset_spec("paper", &spec);
  const ContactParams p = contact_table(spec, 0.5, 0.2).particle;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> sym(-1.0, 1.0), radius(1.2e-3, 3.4e-3);
  ContactBatch b;
  b.size = ContactBatch::kCapacity;
  for (int c = 0; c < b.size; ++c) {
    b.rp[c] = radius(rng), b.ri[c] = radius(rng);
    b.mp[c] = 2500.0 * b.rp[c] * b.rp[c] * b.rp[c], b.mi[c] = 2500.0 * b.ri[c] * b.ri[c] * b.ri[c];
    const Vec3 dir{sym(rng), sym(rng), sym(rng)};
    const Vec3 d = ((b.rp[c] + b.ri[c]) * (0.97 + 0.03 * std::fabs(sym(rng))) / norm(dir)) * dir;
    b.dx[c] = d.x, b.dy[c] = d.y, b.dz[c] = d.z;
    b.vx[c] = 0.1 * sym(rng), b.vy[c] = 0.1 * sym(rng), b.vz[c] = 0.1 * sym(rng);
    b.wpx[c] = 30 * sym(rng), b.wpy[c] = 30 * sym(rng), b.wpz[c] = 30 * sym(rng);
    b.wix[c] = 30 * sym(rng), b.wiy[c] = 30 * sym(rng), b.wiz[c] = 30 * sym(rng);
    b.sx[c] = b.sy[c] = b.sz[c] = b.rx[c] = b.ry[c] = b.rz[c] = 0.0;
  }
  for (auto _ : state) {
    resolve_batch(p, 2.4456e-5, b);
    benchmark::DoNotOptimize(b.fx[0]);
  }
  state.counters["contacts_per_s"] =
      benchmark::Counter(static_cast<double>(b.size) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ContactBatch);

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
