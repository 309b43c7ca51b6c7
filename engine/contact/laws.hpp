// The sub-laws of the contact model (docs/contact-model.md §2-§4, §8), each a small pure
// function over plain parameter and state structs, in the spirit of LAMMPS's GRANULAR
// sub-models: normal, damping, tangential and rolling are separate. engine/contact/model.hpp
// combines them into one contact. SI units. Stateless apart from the springs passed in by
// reference; thread-safe.
#pragma once

#include <cmath>

#include "engine/contact/params.hpp"
#include "engine/vec3.hpp"

namespace repose::engine {

// gamma_n from the coefficient of restitution e in (0, 1]: sqrt(5 L / (L + pi^2)), L = ln(e)^2.
inline double damping_ratio_from_restitution(double e) {
  if (e <= 0.0) return std::sqrt(5.0);
  const double l = std::log(e) * std::log(e);
  return std::sqrt(5.0 * l / (l + M_PI * M_PI));
}

// The dampers below need sqrt(m* k) for k = k_n and k = kt0, both proportional to
// s = sqrt(R* delta): they take ms_root = sqrt(m* s) [sqrt(kg m)], one square root per contact.

// Hertz normal force [N] with restitution-derived damping, never clipped at zero.
//   s = sqrt(R* delta) [m]; k_n = 4/3 E* s; F_n = k_n delta - gamma_n sqrt(m* k_n) u_n,
//   sqrt(m* k_n) = sqrt(4/3 E*) ms_root. u_n > 0 means the pair separates.
inline double hertz_normal_force(const ContactParams& p, double s, double delta, double ms_root,
                                 double u_n) {
  const double kn = (4.0 / 3.0) * p.e_star * s;
  return kn * delta - p.gamma_n * std::sqrt((4.0 / 3.0) * p.e_star) * ms_root * u_n;
}

// Elastic energy stored in a Hertz contact [J]: (8/15) E* sqrt(R*) delta^(5/2).
inline double hertz_energy(double e_star, double s, double delta) {
  return (8.0 / 15.0) * e_star * s * delta * delta;
}

// The Mindlin reference stiffness kt0 = 8 G* sqrt(R* delta) [N/m], s = sqrt(R* delta) [m]. The
// rolling spring uses it as is; the sliding spring uses (2/3) kt0 (mindlin_spring_stiffness).
inline double mindlin_stiffness(const ContactParams& p, double s) {
  return 8.0 * p.g_star * s;
}
inline double mindlin_spring_stiffness(double kt0) {
  return (2.0 / 3.0) * kt0;
}

// The laws below compute every branch and choose at the end, so that a loop over many contacts
// (engine/contact/batch.hpp) vectorises; the results are those of the plain if/else reading.

// The Coulomb coefficient of a law: mu, or +infinity with the no-slip flag. Arithmetic rather than
// a branch (ns / (1 - ns) is 0 or +inf), so a loop over contacts stays vectorisable.
inline double coulomb_cap(double mu, bool no_slip) {
  const double ns = no_slip ? 1.0 : 0.0;
  return mu + ns / (1.0 - ns);
}

// Rotates a history spring onto the tangent plane of n, keeping its length (objectivity).
// A spring of at most 1e-10 m is left as is; one along n becomes zero. The choices are made on
// the scalars (the part along n removed, the length restored), not on vectors: a loop over
// contacts is bound by its count of vector operations.
inline Vec3 project_to_tangent_plane(Vec3 spring, Vec3 n) {
  const double len2 = norm2(spring);
  const bool tiny = len2 <= 1e-20;
  const double along = tiny ? 0.0 : dot(spring, n);
  const Vec3 t = spring - along * n;
  const double t2 = norm2(t);
  const double restore = tiny ? 1.0 : (t2 <= 0.0 ? 0.0 : std::sqrt(len2 / t2));
  return restore * t;
}

// Mindlin "no-slip" tangential force [N] (Di Renzo & Di Maio), total-spring form.
//   kt0 = 8 G* sqrt(R* delta); F_e = -(2/3) kt0 xi; Coulomb test on the elastic part, strict;
//   damping gamma_t sqrt(m* kt0) u_t, sqrt(m* kt0) = sqrt(8 G*) ms_root.
// xi is projected and advanced by u_t dt here. N = |F_n|. Inactive (zero force, xi untouched)
// when N = 0, or mu_s = 0 without no-slip.
inline Vec3 mindlin_tangential_force(const ContactParams& p, double kt0, double normal_abs,
                                     double ms_root, Vec3 n, Vec3 u_t, double dt, Vec3& xi) {
  const double limit = coulomb_cap(p.mu_s, p.sliding_no_slip) * normal_abs;  // +inf: no slip
  const bool active = limit > 0.0;
  const Vec3 advanced = project_to_tangent_plane(xi, n) + dt * u_t;
  const Vec3 fe = (-mindlin_spring_stiffness(kt0)) * advanced;
  const double fe2 = norm2(fe);
  const bool stick = fe2 < limit * limit;
  // Sticking: F = F_e - damping u_t and xi = advanced. Sliding: F = F_e scaled to the cap, and
  // xi = -F / kt, which is `advanced` scaled the same. Inactive: F = 0, xi untouched.
  const double cap = limit / std::sqrt(fe2);
  const double scale = stick ? 1.0 : cap;
  const double damping = p.gamma_t * std::sqrt(8.0 * p.g_star) * ms_root;
  const Vec3 spring = scale * advanced;
  xi = select(active, spring, xi);
  return (active ? scale : 0.0) * fe - ((active && stick) ? damping : 0.0) * u_t;
}

// Rolling resistance torque on P [N m]: linear spring-dashpot-slider with lever arm R*.
//   v_r = -R* n x (w_P - w_I); F_r = -k_r xi_r - eta_r v_r, capped at mu_r N (test on the total);
//   T_P = R* n x F_r (the torque on I is -T_P). k_r = kt0 (the Mindlin stiffness, no 2/3).
// Inactive (zero torque, xi_r untouched) when N = 0, or mu_r = 0 without no-slip.
inline Vec3 rolling_torque(const ContactParams& p, double kr, double normal_abs, double r_eff,
                           Vec3 n, Vec3 dw, double dt, Vec3& xi_r) {
  const double limit = coulomb_cap(p.mu_r, p.rolling_no_slip) * normal_abs;  // +inf: no slip
  const bool active = limit > 0.0;
  const Vec3 v_r = r_eff * cross(dw, n);
  const Vec3 advanced = project_to_tangent_plane(xi_r, n) + dt * v_r;
  const Vec3 fr = (-kr) * advanced - p.eta_r * v_r;
  const double f2 = norm2(fr);
  const bool slip = f2 > limit * limit;
  // Slipping, F_r is scaled to the cap and xi_r = -(F_r + eta_r v_r) / k_r, which is
  // `advanced` + (1 - cap) F_r / k_r for the unscaled F_r.
  const double cap = limit / std::sqrt(f2);
  const double give = slip ? (1.0 - cap) / kr : 0.0;
  xi_r = select(active, advanced + give * fr, xi_r);
  return (active ? r_eff * (slip ? cap : 1.0) : 0.0) * cross(n, fr);
}

// Rayleigh time [s] of a sphere of radius r [m]: pi r sqrt(rho/G) / (0.1631 nu + 0.8766),
// with the material (not effective) shear modulus G [Pa] and the particle density rho [kg/m^3].
inline double rayleigh_time(double r, double density, double shear_modulus, double poisson) {
  return M_PI * r * std::sqrt(density / shear_modulus) / (0.1631 * poisson + 0.8766);
}

}  // namespace repose::engine
