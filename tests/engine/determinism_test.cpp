// Same seed and any thread count give bit-identical trajectories: every force sum runs in a
// fixed order whatever the OpenMP schedule.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "tests/engine/inserted_tiny_drum.hpp"

namespace repose::engine {
namespace {

std::vector<Vec3> trajectory_end(int threads) {
  DemSystem sys = testing::inserted_tiny_drum(threads);
  for (int s = 0; s < 4000; ++s) sys.step();  // falling, colliding, some contacts
  EXPECT_GT(sys.contact_count(), 0u);
  return sys.particles().x;
}

bool bit_equal(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST(Determinism, RepeatableAndIndependentOfThreadCount) {
  const auto one = trajectory_end(1);
  EXPECT_TRUE(bit_equal(one, trajectory_end(1)));
  EXPECT_TRUE(bit_equal(one, trajectory_end(2)));
  EXPECT_TRUE(bit_equal(one, trajectory_end(3)));
}

// 30 000 spheres of 1.4-1.6 mm on a lattice of 2.9 mm, jittered, in the paper drum: enough
// particles for the pair pass's largest blocks (pair_block_size), with thousands of contacts
// across them; 100 steps of pushing apart and falling.
std::vector<Vec3> lattice_end(int threads) {
  DrumSpec spec;
  preset_spec("paper", &spec);
  DemSystem sys(walls_of(spec, omega_of(spec)), contact_table(spec, spec.mu_s, spec.mu_r),
                Vec3{0, 0, -spec.gravity_m_s2}, 2.4e-5, 1.3 * 1.4e-3, threads);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> jitter(-0.1e-3, 0.1e-3), radius(1.4e-3, 1.6e-3);
  constexpr int kSide = 30, kRows = 34;
  constexpr double kSpacing = 2.9e-3;
  for (int a = 0; a < kSide; ++a)
    for (int b = 0; b < kRows; ++b)
      for (int c = 0; c < kSide; ++c)
        sys.add_particle(Vec3{(a - 0.5 * kSide) * kSpacing + jitter(rng),
                              (b - 0.5 * kRows) * kSpacing + jitter(rng),
                              (c - 0.5 * kSide) * kSpacing + jitter(rng)},
                         radius(rng), 2500.0);
  sys.initialise();
  for (int s = 0; s < 100; ++s) sys.step();
  EXPECT_GT(sys.contact_count(), 10000u);
  return sys.particles().x;
}

TEST(Determinism, ALargeBedIsIndependentOfThreadCount) {
  ASSERT_EQ(pair_block_size(30 * 34 * 30), 4096u) << "the bed no longer reaches the largest blocks";
  const auto one = lattice_end(1);
  EXPECT_TRUE(bit_equal(one, lattice_end(2)));
  EXPECT_TRUE(bit_equal(one, lattice_end(3)));
}

}  // namespace
}  // namespace repose::engine
