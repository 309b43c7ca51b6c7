// The contact model's own pieces: its parameter check, the parameters from material inputs, the
// law's label, the elastic energy of a contact and the wall geometry helpers.
#include "engine/contact/model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/contact/geometry.hpp"

namespace repose::engine {
namespace {

TEST(ContactModel, ValidateNamesTheFaultyParameter) {
  ContactParams p = contact_params(1.325e6, 4e5, 0.5, 0.0, 0.0, 0.8, 0.35);
  EXPECT_EQ(p.validate(), "");
  p.gamma_t = -0.1;
  EXPECT_NE(p.validate().find("gamma_t"), std::string::npos) << p.validate();
  p.gamma_t = 0.0;
  p.mu_r = std::nan("");
  EXPECT_NE(p.validate().find("mu_r"), std::string::npos) << p.validate();
  ContactTable t;
  EXPECT_EQ(t.validate(), "");  // all zero: no force, but in the domain
  t.cylinder.e_star = -1.0;
  EXPECT_EQ(t.validate().rfind("cylinder: e_star", 0), 0u) << t.validate();
}

TEST(ContactModel, InfiniteFrictionBecomesTheNoSlipFlag) {
  const double inf = std::numeric_limits<double>::infinity();
  const ContactParams p = contact_params(1e6, 4e5, 0.5, 0.1, 0.2, inf, 0.3);
  EXPECT_TRUE(p.sliding_no_slip);
  EXPECT_EQ(p.mu_s, 0.0);
  EXPECT_FALSE(p.rolling_no_slip);
  EXPECT_EQ(p.mu_r, 0.3);
  EXPECT_EQ(p.gamma_n, damping_ratio_from_restitution(0.5));
  EXPECT_EQ(p.gamma_t, 0.1);
  EXPECT_EQ(p.eta_r, 0.2);
}

TEST(ContactModel, LawLabelIsNameSlashVersion) {
  EXPECT_EQ(contact_law_label(), "hertz-mindlin-rolling/mercurydpm-2023.04");
}

TEST(ContactModel, ElasticEnergyIsHertzPlusBothSprings) {
  ContactParams p;
  p.e_star = 1e6;
  p.g_star = 4e5;
  ContactHistory h;
  h.xi = {1e-6, 0.0, 0.0};
  h.xi_r = {0.0, 2e-6, 0.0};
  const double r_eff = 1e-3, delta = 1e-5, s = std::sqrt(r_eff * delta);
  const double kt0 = 8.0 * p.g_star * s;
  const double expected = 8.0 / 15.0 * p.e_star * std::sqrt(r_eff) * std::pow(delta, 2.5) +
                          0.5 * (2.0 / 3.0) * kt0 * 1e-12 + 0.5 * kt0 * 4e-12;
  EXPECT_NEAR(contact_elastic_energy(p, r_eff, delta, h), expected, 1e-12 * expected);
}

TEST(ContactGeometry, WallsPointIntoTheParticle) {
  const double radius = 0.07, r = 2e-3;
  const Vec3 x{0.0, 0.0, -(radius - 0.5 * r)};  // overlapping the cylinder's bottom by r/2
  ASSERT_TRUE(may_touch_cylinder(x, r, radius));
  const WallGeometry c = cylinder_geometry(x, r, radius);
  EXPECT_NEAR(c.delta, 0.5 * r, 1e-15);
  EXPECT_EQ(c.n.z, 1.0);  // towards the axis
  const double half = 0.01;
  const Vec3 top{0.0, half - 0.75 * r, 0.0};  // overlapping the top plate by r/4
  EXPECT_NEAR(end_wall_geometry(top, r, half, 1.0).delta, 0.25 * r, 1e-15);
  EXPECT_EQ(end_wall_geometry(top, r, half, 1.0).n.y, -1.0);
  EXPECT_LT(end_wall_geometry(top, r, half, -1.0).delta, 0.0);
  EXPECT_EQ(end_wall_geometry(top, r, half, -1.0).n.y, 1.0);
}

}  // namespace
}  // namespace repose::engine
