// Renumbering particles in cell order (DemSystem::set_sort_interval) changes only where they sit
// in memory: matched by Particles::id, a run that re-sorts at every rebuild follows the same
// trajectory as one that never does, up to the rounding of a different summation order. A
// contact history carried with the wrong sign after two members swap roles would not.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/engine/inserted_tiny_drum.hpp"

namespace repose::engine {
namespace {

DemSystem tiny_drum(int sort_interval) {
  DemSystem sys = testing::inserted_tiny_drum(1);
  sys.set_sort_interval(sort_interval);  // after the set-up's own sort at initialise()
  return sys;
}

TEST(SpatialSort, RenumberingKeepsTheTrajectory) {
  // The bed falls and piles up; 2000 steps because the flow is chaotic: a 1e-15 m nudge grows to
  // about 1e-12 m by then and to millimetres by 6000 steps. Without the sign flip of the
  // tangential spring the difference at 2000 steps is about 2 cm.
  DemSystem plain = tiny_drum(0);
  DemSystem sorted = tiny_drum(1);
  for (int s = 0; s < 2000; ++s) {
    plain.step();
    sorted.step();
  }
  ASSERT_GT(sorted.rebuilds(), 10);
  ASSERT_GT(sorted.contact_count(), 100u);
  const Particles& a = plain.particles();
  const Particles& b = sorted.particles();
  ASSERT_EQ(a.size(), b.size());
  std::vector<std::size_t> index_a(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) index_a[a.id[k]] = k;
  double max_dx = 0.0;
  std::size_t moved = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::size_t i = index_a[b.id[k]];
    max_dx = std::max(max_dx, norm(a.x[i] - b.x[k]));
    moved += i != k ? 1 : 0;
  }
  EXPECT_GT(moved, a.size() / 10) << "the re-sorts renumbered particles";
  EXPECT_LT(max_dx, 1e-9) << "max position difference [m]";
}

}  // namespace
}  // namespace repose::engine
