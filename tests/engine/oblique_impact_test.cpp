// Oblique impact of a sphere on a flat wall (Di Renzo & Di Maio 2004's benchmark): in gross
// sliding the rebound follows impulse theory, at small angles the contact point's tangential
// velocity reverses (tangential compliance of the Mindlin spring). And a normal impact from far
// away on the plate and on the cylinder, across several list builds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/dem_system.hpp"
#include "free_space.hpp"

namespace repose::engine {
namespace {

struct Rebound {
  double v_t;    // centre tangential velocity after impact [m/s]
  double omega;  // spin about z after impact [rad/s]
};

// A sphere of radius r hits the plate at y = -L/2 with normal speed vn and tangential speed vt.
Rebound impact(double vn, double vt, double mu, double e, double r = 2e-3) {
  ContactTable table;
  table.end_wall = testing::pp_params(e, mu, 0.0);
  const double dt = rayleigh_time(r, testing::kDensity, 4e5, 0.4) / 50.0;
  const double length = 0.1;
  DemSystem sys(testing::plates_only(length), table, Vec3{}, dt, 0.2 * r, 1);
  sys.add_particle({0, -0.5 * length + r + 1e-5, 0}, r, testing::kDensity, {vt, -vn, 0});
  sys.initialise();
  bool touched = false;
  for (int s = 0; s < 500000; ++s) {
    sys.step();
    const bool overlap = sys.particles().x[0].y < -0.5 * length + r;
    if (overlap) touched = true;
    if (touched && !overlap) break;
  }
  return {sys.particles().v[0].x, sys.particles().w[0].z};
}

TEST(ObliqueImpact, GrossSlidingFollowsImpulseTheory) {
  // Elastic normal (e = 1, so F_n >= 0 throughout and the friction impulse is exactly mu times the
  // normal impulse 2 m vn). Sliding throughout when vt/vn > 3.5 mu (1 + e):
  // dv_t = -mu (1 + e) vn and w R = -2.5 mu (1 + e) vn.
  const double mu = 0.3, e = 1.0, r = 2e-3;
  for (double vn : {0.2, 1.0}) {
    const Rebound b = impact(vn, 4.0 * vn, mu, e, r);
    EXPECT_NEAR((4.0 * vn - b.v_t) / (mu * (1 + e) * vn), 1.0, 0.01) << "vn = " << vn;
    // The lever arm is R - delta/2 (docs/contact-model.md §1), a few percent short of R at impact.
    EXPECT_NEAR(-b.omega * r / (2.5 * mu * (1 + e) * vn), 1.0, 0.04) << "vn = " << vn;
    EXPECT_LT(-b.omega * r, 2.5 * mu * (1 + e) * vn);
  }
}

TEST(ObliqueImpact, SpinAndTangentialImpulseAgreeAtEveryAngle) {
  // Friction acts at the contact point only: I dw = (R - delta/2) m dv_t, so dw R is just under
  // 2.5 dv_t for a sphere (delta/2 is a few percent of R here);
  // below the sliding threshold the tangential impulse stays under the Coulomb bound.
  const double r = 2e-3, vn = 0.5, mu = 0.3, e = 0.5;
  for (double ratio : {0.1, 0.5, 1.0, 2.0, 4.0}) {
    const Rebound b = impact(vn, ratio * vn, mu, e, r);
    const double dvt = ratio * vn - b.v_t;
    EXPECT_NEAR(-b.omega * r / (2.5 * dvt), 1.0, 0.03) << "ratio " << ratio;
    EXPECT_LT(-b.omega * r, 2.5 * dvt);
    EXPECT_GT(dvt, 0.0);
    // |F_n| exceeds F_n in the short attractive tail, so allow 10 % over mu (1 + e) vn.
    EXPECT_LT(dvt, 1.1 * mu * (1 + e) * vn);
    if (ratio <= 1.0) {
      // Sticking regime: the contact-point velocity is strongly reduced.
      EXPECT_LT(std::fabs(b.v_t + r * b.omega), 0.5 * ratio * vn) << "ratio " << ratio;
    }
  }
}

TEST(ObliqueImpact, FrictionlessWallLeavesTangentialMotionAlone) {
  const Rebound b = impact(1.0, 0.5, 0.0, 0.5);
  EXPECT_DOUBLE_EQ(b.v_t, 0.5);
  EXPECT_DOUBLE_EQ(b.omega, 0.0);
}

TEST(WallImpact, ASphereLaunchedFromFarAwayReboundsFromEachWall) {
  // Launched from the drum's middle, many skins from either wall: only a particle near a wall at
  // a list build is tested against it, so this holds only if the builds on the way keep that
  // set current. Elastic and frictionless: the normal speed comes back whole.
  const double r = 2e-3, vn = 0.5, length = 0.1, radius = 0.05;
  ContactTable table;
  table.end_wall = testing::pp_params(1.0, 0.0, 0.0);
  table.cylinder = table.end_wall;
  const double dt = rayleigh_time(r, testing::kDensity, 4e5, 0.4) / 50.0;
  for (bool cylinder : {false, true}) {
    DrumWalls walls = testing::plates_only(length);
    if (cylinder) walls.cylinder = true, walls.periodic_axial = true, walls.radius_m = radius;
    DemSystem sys(walls, table, Vec3{}, dt, 0.2 * r, 1);
    const Vec3 v0 = cylinder ? Vec3{0, 0, -vn} : Vec3{0, -vn, 0};
    sys.add_particle({0, 0, 0}, r, testing::kDensity, v0);
    sys.initialise();
    double deepest = 0.0;  // largest overlap with the wall [m]
    const int steps = static_cast<int>(2.0 * (0.5 * length) / vn / dt);
    for (int s = 0; s < steps; ++s) {
      sys.step();
      const Vec3 x = sys.particles().x[0];
      const double gap =
          cylinder ? radius - std::sqrt(x.x * x.x + x.z * x.z) - r : x.y + 0.5 * length - r;
      deepest = std::max(deepest, -gap);
    }
    const Vec3 v = sys.particles().v[0];
    EXPECT_NEAR(cylinder ? v.z : v.y, vn, 1e-3 * vn) << (cylinder ? "cylinder" : "plate");
    EXPECT_GT(deepest, 0.0) << "never reached the wall";
    EXPECT_LT(deepest, 0.1 * r) << "went through the wall";
  }
}

}  // namespace
}  // namespace repose::engine
