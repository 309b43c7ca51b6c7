// Contact laws against closed-form numbers (docs/contact-model.md §2-§4, §8, §13.4).
#include "engine/contact/laws.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace repose::engine {
namespace {

TEST(ContactLaws, DampingRatioForRestitutionHalf) {
  // gamma_n = sqrt(5 L / (L + pi^2)), L = ln(0.5)^2 = 0.48045.
  EXPECT_NEAR(damping_ratio_from_restitution(0.5), 0.48177, 1e-5);
  EXPECT_DOUBLE_EQ(damping_ratio_from_restitution(1.0), 0.0);
  EXPECT_NEAR(damping_ratio_from_restitution(0.0), std::sqrt(5.0), 1e-12);
}

TEST(ContactLaws, RayleighTimeOfSmallestPaperParticle) {
  // §13.4: R = 0.9205 mm, rho = 634.5, G = 4e5 Pa, nu = 0.4 -> 1.2229e-4 s.
  EXPECT_NEAR(rayleigh_time(0.9205e-3, 634.5, 4.0e5, 0.4), 1.2229e-4, 1e-8);
}

TEST(ContactLaws, HertzForceIsNotClippedWhenDampingDominates) {
  ContactParams p;
  p.e_star = 1e6;
  p.gamma_n = damping_ratio_from_restitution(0.5);
  const double delta = 1e-7, r_eff = 1e-3, s = std::sqrt(r_eff * delta);
  const double ms_root = std::sqrt(1e-6 * s);  // m* = 1 mg
  // Separating fast at tiny overlap: damping exceeds the spring, the force turns attractive.
  EXPECT_LT(hertz_normal_force(p, s, delta, ms_root, 1.0), 0.0);
  // At rest the force is the Hertz spring (4/3) E* sqrt(R*) delta^1.5.
  EXPECT_NEAR(hertz_normal_force(p, s, delta, ms_root, 0.0),
              4.0 / 3.0 * 1e6 * std::sqrt(r_eff) * std::pow(delta, 1.5), 1e-15);
}

TEST(ContactLaws, ProjectionKeepsLengthAndRemovesNormalPart) {
  const Vec3 n{0.0, 0.0, 1.0};
  const Vec3 out = project_to_tangent_plane(Vec3{3e-6, 0.0, 4e-6}, n);
  EXPECT_NEAR(out.z, 0.0, 1e-20);
  EXPECT_NEAR(norm(out), 5e-6, 1e-18);
  EXPECT_NEAR(out.x, 5e-6, 1e-18);
}

TEST(ContactLaws, MindlinSticksBelowAndSlipsAboveCoulomb) {
  ContactParams p;
  p.g_star = 4e5;
  p.mu_s = 0.5;
  const double kt0 = 8.0 * p.g_star * 1e-5;       // s = 1e-5 m
  const double ms_root = std::sqrt(1e-6 * 1e-5);  // m* = 1 mg
  const Vec3 n{0, 0, 1};
  Vec3 xi{};
  // A small displacement sticks: F = -(2/3) kt0 u dt.
  Vec3 f = mindlin_tangential_force(p, kt0, 1.0, ms_root, n, Vec3{1e-3, 0, 0}, 1e-3, xi);
  EXPECT_NEAR(f.x, -(2.0 / 3.0) * kt0 * 1e-6, 1e-15);
  // A large one slips at mu N and the spring is reset to the slip value.
  f = mindlin_tangential_force(p, kt0, 1e-6, ms_root, n, Vec3{10.0, 0, 0}, 1e-3, xi);
  EXPECT_NEAR(norm(f), 0.5e-6, 1e-18);
  EXPECT_NEAR(-(2.0 / 3.0) * kt0 * xi.x, f.x, 1e-18);
  // No-slip never caps.
  p.sliding_no_slip = true;
  Vec3 xi2{};
  f = mindlin_tangential_force(p, kt0, 1e-6, ms_root, n, Vec3{10.0, 0, 0}, 1e-3, xi2);
  EXPECT_NEAR(f.x, -(2.0 / 3.0) * kt0 * 1e-2, 1e-12);
  // Zero friction: no force and the spring is not touched.
  p.sliding_no_slip = false;
  p.mu_s = 0.0;
  Vec3 xi3{1e-6, 0, 0};
  f = mindlin_tangential_force(p, kt0, 1.0, ms_root, n, Vec3{1.0, 0, 0}, 1e-3, xi3);
  EXPECT_EQ(norm(f), 0.0);
  EXPECT_EQ(xi3.x, 1e-6);
}

TEST(ContactLaws, RollingTorqueCapIsMuRTimesRStarTimesN) {
  ContactParams p;
  p.mu_r = 0.35;
  const double kr = 1000.0, r_eff = 2e-3, normal = 0.1;
  const Vec3 n{0, 0, 1};
  Vec3 xi_r{};
  // Spinning hard about x: the rolling spring saturates at mu_r N; torque magnitude mu_r R* N.
  const Vec3 t = rolling_torque(p, kr, normal, r_eff, n, Vec3{1000.0, 0, 0}, 1e-3, xi_r);
  EXPECT_NEAR(norm(t), 0.35 * r_eff * normal, 1e-15);
  // The torque opposes the relative rotation.
  EXPECT_LT(t.x, 0.0);
  // Co-rotation (dw = 0) gives no torque and leaves a zero spring at zero.
  Vec3 xi_zero{};
  EXPECT_EQ(norm(rolling_torque(p, kr, normal, r_eff, n, Vec3{}, 1e-3, xi_zero)), 0.0);
}

}  // namespace
}  // namespace repose::engine
