// A particle resting on the rotating cylinder with infinite sliding and rolling friction
// (docs/contact-model.md §13.5) is carried along and co-rotates with the drum: v_r = 0, so the
// rolling model must use the wall's own angular velocity (the peers' wall models do not).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/dem_system.hpp"
#include "free_space.hpp"

namespace repose::engine {
namespace {

TEST(RotatingWall, NoSlipParticleIsCarriedAndCoRotates) {
  const double r = 2e-3, radius = 0.07, omega = 2.0;
  ContactTable table;
  table.cylinder = testing::pp_params(0.5, 0.0, 0.0);
  table.cylinder.sliding_no_slip = true;
  table.cylinder.rolling_no_slip = true;
  DrumWalls walls;
  walls.radius_m = radius;
  walls.length_m = 0.02;
  walls.periodic_axial = true;
  walls.omega_rad_s = omega;
  const double dt = rayleigh_time(r, testing::kDensity, 4e5, 0.4) * 0.2;
  DemSystem sys(walls, table, Vec3{0, 0, -9.81}, dt, 0.2 * r, 1);
  // Start in rigid co-rotation: v = omega y x x, w = omega y.
  const Vec3 x0{0, 0, -radius + r - 1e-6};
  sys.add_particle(x0, r, testing::kDensity, cross(Vec3{0, omega, 0}, x0), Vec3{0, omega, 0});
  sys.initialise();
  const double seconds = 0.3;
  const int steps = static_cast<int>(seconds / dt);
  for (int s = 0; s < steps; ++s) sys.step();
  const Vec3 x = sys.particles().x[0];
  const Vec3 w = sys.particles().w[0];
  // Rotation about +y carries the bottom point towards -x.
  const double angle = std::atan2(-x.x, -x.z);
  EXPECT_NEAR(angle / (omega * seconds), 1.0, 0.03);
  EXPECT_NEAR(w.y / omega, 1.0, 0.03);
  EXPECT_NEAR(w.x, 0.0, 1e-3 * omega);
  EXPECT_NEAR(w.z, 0.0, 1e-3 * omega);
  // Still carried at the rim speed (no slip at the contact).
  EXPECT_NEAR(norm(sys.particles().v[0]) / (omega * (radius - r)), 1.0, 0.03);
}

}  // namespace
}  // namespace repose::engine
