// Google Benchmark of the DEM inner loop: one contact through the three sub-models, a full
// batch of pair contacts through the SIMD loop (the pair pass's contact maths, on its own), the
// neighbour-list build on a bed of the paper drum's size, and whole steps of a settled tiny
// drum. Reports contacts, pairs or particle-steps per second as counters.
#include <benchmark/benchmark.h>

#include <random>

#include "engine/contact/batch.hpp"
#include "engine/contact/laws.hpp"
#include "engine/drum/fill.hpp"
#include "engine/drum/settle.hpp"
#include "engine/drum/setup.hpp"
#include "engine/drum/time_step.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/random.hpp"
#include "engine/spatial_sort.hpp"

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

// The list build on the paper drum's 25 860 spheres (its PSD and skin) placed at random in a
// 14 x 18 x 4 cm box, overlaps allowed, about as many pairs per sphere as in its flowing bed:
// the build that the flowing drum repeats every 20-30 steps. Anchors (one / two threads, the
// AVX-512 machine of docs/validation.md): here 9.2 / 4.9 ms before the search from the larger
// member and 6.8 / 3.7 ms after; the flowing bed's own build 8.7 / 4.6 and 6.9 / 3.7 ms; and
// 0.8 ms of force passes per step of that bed on one thread.
void BM_NeighborListBuild(benchmark::State& state) {
  DrumSpec spec;
  preset_spec("paper", &spec);
  const SizeDistribution psd = *spec_psd(spec);
  Random rng(5);
  const std::size_t n = 25860;
  std::vector<Vec3> x(n);
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) {
    r[i] = psd.sample_radius(rng);  // (radii and places independent: only the places are sorted)
    x[i] = {-0.07 + 0.14 * rng.uniform(), -0.09 + 0.18 * rng.uniform(),
            -0.07 + 0.04 * rng.uniform()};
  }
  CellGridBox box;
  box.lo = {-0.07, -0.09, -0.07};
  box.hi = {0.07, 0.09, -0.03};
  // Numbered in cell order, as the drum's periodic re-sort leaves them (longest axis first).
  CellOrder order;
  order.lo = box.lo;
  order.cell = 2.0 * psd.max_radius() + skin_of(psd);
  order.axis = {1, 0, 2};
  order.cells = {1e9, std::floor(0.14 / order.cell), std::floor(0.04 / order.cell)};
  order.radix = {order.cells[1], order.cells[2]};
  reorder(x, cell_order(x, order));
  const int threads = static_cast<int>(state.range(0));
  NeighborList list;
  list.build(x, r, box, skin_of(psd), threads, pair_block_size(n));
  for (auto _ : state) list.build(x, r, box, skin_of(psd), threads, pair_block_size(n));
  state.counters["pairs"] = static_cast<double>(list.pairs());
}
BENCHMARK(BM_NeighborListBuild)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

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
