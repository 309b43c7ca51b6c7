// A sphere on a tilted flat wall with infinite sliding friction (docs/contact-model.md §13.3): it
// stays at rest while tan(theta) <= mu_r (wall lever arm R* = R) and rolls away above.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/dem_system.hpp"
#include "free_space.hpp"

namespace repose::engine {
namespace {

// Downhill travel [m] after `seconds` on a wall tilted so that tan(theta) = slope.
double travel_on_incline(double slope, double mu_r, double seconds = 0.3) {
  const double r = 2e-3, g = 9.81, theta = std::atan(slope);
  ContactTable table;
  table.end_wall = testing::pp_params(0.5, 0.0, mu_r);
  table.end_wall.sliding_no_slip = true;
  const double dt = rayleigh_time(r, testing::kDensity, 4e5, 0.4) * 0.2;
  const double length = 0.1;
  const Vec3 gravity{g * std::sin(theta), -g * std::cos(theta), 0.0};
  DemSystem sys(testing::plates_only(length), table, gravity, dt, 0.2 * r, 1);
  // Start at the static Hertz overlap so the sphere does not bounce.
  const double mass = 4.0 / 3.0 * M_PI * r * r * r * testing::kDensity;
  const double delta =
      std::pow(3.0 * mass * g * std::cos(theta) / (4.0 * 1.325e6 * std::sqrt(r)), 2.0 / 3.0);
  sys.add_particle({0, -0.5 * length + r - delta, 0}, r, testing::kDensity);
  sys.initialise();
  const int steps = static_cast<int>(seconds / dt);
  for (int s = 0; s < steps; ++s) sys.step();
  return sys.particles().x[0].x;
}

TEST(Incline, SticksBelowRollingFrictionAngle) {
  EXPECT_LT(std::fabs(travel_on_incline(0.9 * 0.3, 0.3)), 1e-5);
}

TEST(Incline, RollsAboveRollingFrictionAngle) {
  EXPECT_GT(travel_on_incline(1.1 * 0.3, 0.3), 1e-3);
}

TEST(Incline, RollsWithoutRollingFriction) {
  // Pure rolling without slip: a = (5/7) g sin(theta); after 0.3 s, x = a t^2 / 2.
  const double slope = 0.2, theta = std::atan(slope);
  const double expected = 0.5 * (5.0 / 7.0) * 9.81 * std::sin(theta) * 0.3 * 0.3;
  EXPECT_NEAR(travel_on_incline(slope, 0.0) / expected, 1.0, 0.01);
}

}  // namespace
}  // namespace repose::engine
