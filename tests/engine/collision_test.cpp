// Head-on collisions of equal spheres (docs/contact-model.md §13.1-2): restitution independent of
// the impact speed, and the undamped Hertz contact time against theory.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/dem_system.hpp"
#include "free_space.hpp"

namespace repose::engine {
namespace {

struct Collision {
  double restitution;  // measured: -v_rel_after / v_rel_before
  double contact_time_s;
};

// Two spheres of radius r, `gap` apart, approach each other along x at relative speed v (the
// neighbour list's skin is 0.2 r).
Collision collide(double e, double v, double r = 1e-3, double gap = 0.5e-3) {
  ContactTable table;
  table.particle = testing::pp_params(e, 0.0, 0.0);
  const double dt = rayleigh_time(r, testing::kDensity, 4e5, 0.4) / 50.0;
  DemSystem sys(testing::free_space(), table, Vec3{}, dt, 0.2 * r, 1);
  sys.add_particle({-r - gap / 2, 0, 0}, r, testing::kDensity, {v / 2, 0, 0});
  sys.add_particle({r + gap / 2, 0, 0}, r, testing::kDensity, {-v / 2, 0, 0});
  sys.initialise();
  int contact_steps = 0;
  bool touched = false;
  for (int s = 0; s < 200000; ++s) {
    sys.step();
    const auto& p = sys.particles();
    const bool overlap = p.x[1].x - p.x[0].x < 2 * r;
    if (overlap) {
      touched = true;
      ++contact_steps;
    } else if (touched) {
      break;
    }
  }
  const auto& p = sys.particles();
  return {(p.v[1].x - p.v[0].x) / v, contact_steps * dt};
}

TEST(Collision, RestitutionIsHalfAtEveryImpactSpeed) {
  for (double v : {0.05, 0.5, 2.0}) {
    EXPECT_NEAR(collide(0.5, v).restitution, 0.500, 0.003) << "v = " << v;
  }
}

TEST(Collision, OtherRestitutionsAreMetToo) {
  for (double e : {0.1, 0.3, 0.7, 0.9}) {
    EXPECT_NEAR(collide(e, 0.5).restitution, e, 0.003) << "e = " << e;
  }
}

TEST(Collision, APairListedApartIsFoundWhenItCloses) {
  // 0.15 r apart at the build, within the 0.2 r skin: a slot of the list that is not a contact
  // yet. The spheres touch before the next build, which its contact test has to see.
  const Collision far = collide(0.5, 0.5, 1e-3, 0.15e-3);
  const Collision reference = collide(0.5, 0.5);
  EXPECT_NEAR(far.restitution, 0.500, 0.003);
  EXPECT_NEAR(far.contact_time_s / reference.contact_time_s, 1.0, 0.02);
}

TEST(Collision, UndampedHertzContactTimeMatchesTheory) {
  // t = 2.214 (rho / E*)^0.4 v^-0.2 d for equal spheres (exact constant 3.218 (m*/K)^0.4 v^-0.2).
  const double r = 1e-3;
  for (double v : {0.1, 1.0}) {
    const Collision c = collide(1.0, v, r);
    const double theory =
        2.214 * std::pow(testing::kDensity / 1.325e6, 0.4) * std::pow(v, -0.2) * 2 * r;
    EXPECT_NEAR(c.contact_time_s / theory, 1.0, 0.02) << "v = " << v;
    EXPECT_NEAR(c.restitution, 1.0, 1e-3);
  }
}

TEST(Collision, DampedContactLastsAboutNinePercentLonger) {
  // docs/contact-model.md §2: with gamma_n = 0.4818 the duration is 3.5185 / 3.218 = 1.093x.
  const double ratio = collide(0.5, 0.5).contact_time_s / collide(1.0, 0.5).contact_time_s;
  EXPECT_NEAR(ratio, 3.5185 / 3.218, 0.02);
}

}  // namespace
}  // namespace repose::engine
