// AoR geometry (docs/contact-model.md §13.6) and the paper's steady-state rule on synthetic series.
#include "engine/drum/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/drum/bed_metrics.hpp"
#include "engine/random.hpp"

namespace repose::engine {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(Aor, SymmetricBedIsZeroAndSignDoesNotDependOnRotation) {
  const Vec3 g{0, 0, -9.81};
  EXPECT_NEAR(aor_from_centre_of_mass({0, 0.01, -0.03}, g), 0.0, 1e-12);
  const double a = aor_from_centre_of_mass({-0.02, 0, -0.02}, g);
  EXPECT_NEAR(a, 45 * kDeg, 1e-12);
  EXPECT_NEAR(aor_from_centre_of_mass({0.02, 0, -0.02}, g), a, 1e-12);  // other direction
  // The axial coordinate plays no part.
  EXPECT_NEAR(aor_from_centre_of_mass({-0.02, 5.0, -0.02}, g), a, 1e-12);
  EXPECT_NEAR(aor_from_centre_of_mass({-std::sin(37 * kDeg), 0, -std::cos(37 * kDeg)}, g),
              37 * kDeg, 1e-12);
}

TEST(SteadyState, FindsThePlateauAfterARamp) {
  Random rng(5);
  std::vector<double> t, y;
  for (int i = 1; i <= 300; ++i) {
    const double ti = 0.1 * i;
    t.push_back(ti);
    const double base = ti < 5.0 ? 8.0 * ti : 40.0;  // ramp to 40 deg over 5 s
    y.push_back(base + 0.5 * (rng.uniform() - 0.5));
  }
  const SteadyState s = find_steady(t, y, 10);
  ASSERT_TRUE(s.steady);
  EXPECT_GT(s.from_s, 5.0);
  EXPECT_LT(s.from_s, 6.1);
  EXPECT_NEAR(s.mean, 40.0, 0.05);
  EXPECT_NEAR(s.to_s, 30.0, 1e-9);
}

TEST(SteadyState, DriftingSeriesIsSteadyOnlyAtTheEnd) {
  std::vector<double> t, y;
  for (int i = 1; i <= 200; ++i) {
    t.push_back(0.1 * i);
    y.push_back(0.5 * 0.1 * i + 0.01 * ((i * 7919) % 13));  // drifts 0.5 deg/s
  }
  const SteadyState s = find_steady(t, y, 10);
  EXPECT_GT(s.from_s, 19.0);
}

TEST(SteadyState, LiteralOneSigmaBandIsResetByNoise) {
  // Why the engine uses 2 sigma: with k = 1 the noise of the last window's own mean makes some
  // moving mean leave the band and the onset jumps late on a perfectly steady series.
  Random rng(5);
  std::vector<double> t, y;
  for (int i = 1; i <= 300; ++i) {
    t.push_back(0.1 * i);
    y.push_back(40.0 + 0.5 * (rng.uniform() - 0.5));
  }
  EXPECT_LT(find_steady(t, y, 10).from_s, 2.0);
  EXPECT_GT(find_steady(t, y, 10, 1.0).from_s, 10.0);
}

TEST(BedMetrics, CircleSegmentAreas) {
  EXPECT_NEAR(circle_area_below(1.0, -1.0), 0.0, 1e-12);
  EXPECT_NEAR(circle_area_below(1.0, 0.0), M_PI / 2, 1e-12);
  EXPECT_NEAR(circle_area_below(1.0, 1.0), M_PI, 1e-12);
  // 40 % of the circle lies below h = -0.157736 R (solved by bisection).
  EXPECT_NEAR(circle_area_below(1.0, -0.157736) / M_PI, 0.40, 1e-5);
}

}  // namespace
}  // namespace repose::engine
