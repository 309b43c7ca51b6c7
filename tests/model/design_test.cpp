#include "model/design.hpp"

#include <gtest/gtest.h>

#include <set>

#include "model/reference_models.hpp"

namespace repose::model {
namespace {

TEST(Design, PaperGridIs4By20By20) {
  const auto g = paper_grid();
  ASSERT_EQ(g.size(), 1600u);
  std::set<long> fr, s, r;
  for (const auto& o : g) {
    fr.insert(std::lround(o.froude * 1e6));
    s.insert(std::lround(o.mu_s * 1e6));
    r.insert(std::lround(o.mu_r * 1e6));
  }
  EXPECT_EQ(fr.size(), 4u);
  EXPECT_EQ(s.size(), 20u);
  EXPECT_EQ(r.size(), 20u);
  EXPECT_NEAR(g.front().mu_s, 0.05, 1e-12);
  EXPECT_NEAR(g.back().mu_r, 1.0, 1e-12);
}

// Unit-cube coordinates of a design point in the default box.
std::array<double, 3> unit(const Observation& o) {
  const double rpm = rpm_from_froude(o.froude, o.drum_diameter_m);
  return {(rpm - 5.0) / 25.0, (o.mu_s - 0.05) / 0.95, (o.mu_r - 0.05) / 0.95};
}

TEST(Design, SobolFirstPointsAreTheKnownSequence) {
  const auto d = sobol_design(3);
  // Sobol points 1..3 in all three dimensions: (0.5,0.5,0.5), (0.75,0.25,0.25), (0.25,0.75,0.75).
  const double want[3][3] = {{0.5, 0.5, 0.5}, {0.75, 0.25, 0.25}, {0.25, 0.75, 0.75}};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(unit(d[i])[k], want[i][k], 1e-9) << i << "," << k;
}

TEST(Design, SobolAndLhsStratifyEachDimension) {
  for (const auto& d : {sobol_design(64, {}, 0), latin_hypercube(64, {}, 3)}) {
    // Sobol (first 64 after the origin: shifted by one, so allow one double) and LHS: every 1/16
    // stratum of every dimension holds about 64/16 = 4 points.
    for (int k = 0; k < 3; ++k) {
      std::vector<int> count(16, 0);
      for (const auto& o : d) ++count[std::min(15, static_cast<int>(unit(o)[k] * 16))];
      for (int c : count) {
        EXPECT_GE(c, 3);
        EXPECT_LE(c, 5);
      }
    }
  }
}

TEST(Design, AdaptivePicksTheLargestVarianceFirstAndSpreads) {
  const Model m = *reference_model("paper");
  const auto candidates = paper_grid();
  const auto next = adaptive_next(m, candidates, 8, kPaperNoiseSdDeg);
  ASSERT_EQ(next.size(), 8u);
  double best = 0;
  for (const auto& c : candidates) {
    Eigen::VectorXd g(6);
    evaluate(m.form, std::span<const double>(m.params.data(), 6), c,
             std::span<double>(g.data(), 6));
    best = std::max(best, g.dot(m.covariance * g));
  }
  Eigen::VectorXd g(6);
  evaluate(m.form, std::span<const double>(m.params.data(), 6), next[0],
           std::span<double>(g.data(), 6));
  EXPECT_NEAR(g.dot(m.covariance * g), best, 1e-12 * best);
  std::set<std::tuple<long, long, long>> distinct;
  for (const auto& o : next)
    distinct.insert(
        {std::lround(o.froude * 1e6), std::lround(o.mu_s * 1e6), std::lround(o.mu_r * 1e6)});
  EXPECT_EQ(distinct.size(), 8u);
}

}  // namespace
}  // namespace repose::model
