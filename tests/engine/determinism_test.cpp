// Same seed and any thread count give bit-identical trajectories: every force sum runs in a
// fixed order whatever the OpenMP schedule.
#include <gtest/gtest.h>

#include <cstring>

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

}  // namespace
}  // namespace repose::engine
