// The contact model (docs/contact-model.md): Hertz normal force with restitution damping,
// Mindlin no-slip sliding friction and a spring-dashpot-slider rolling resistance, the same for
// particle pairs and walls. resolve_contact turns one contact's geometry and kinematics
// (engine/contact/geometry.hpp builds them for each kind) into its force and torques;
// contact_elastic_energy is what its springs store. SI units. Pure apart from the springs passed
// in by reference; thread-safe.
#pragma once

#include <string>
#include <string_view>

#include "engine/contact/laws.hpp"

namespace repose::engine {

// Which law the engine computes, written into every resolved spec and stored result: results
// are comparable only when name and version match, so any change of a formula bumps the version.
struct ContactLawId {
  std::string_view name;
  std::string_view version;
  std::string_view normal;  // one line per sub-law, for people reading a stored spec
  std::string_view tangential;
  std::string_view rolling;
};

inline constexpr ContactLawId kContactLaw{
    "hertz-mindlin-rolling",
    "mercurydpm-2023.04",
    "Hertz, k_n = 4/3 E* sqrt(R* delta), restitution damping, not clipped",
    "Mindlin no-slip, F = -(2/3) 8 G* sqrt(R* delta) xi, history projected",
    "spring-dashpot-slider, k_r = 8 G* sqrt(R* delta), lever arm R*, cap mu_r N",
};

// "name/version", the label results carry.
std::string contact_law_label();

// Everything one contact needs besides its kind's parameters.
struct ContactInput {
  Vec3 n;        // unit normal from I towards P
  double delta;  // overlap [m]
  double r_eff;  // R* [m]
  double m_eff;  // m* [kg]
  Vec3 u;        // contact velocity of P relative to I [m/s]
  Vec3 dw;       // w_P - w_I [rad/s]
};

struct ContactOutput {
  Vec3 force;       // on P [N]
  Vec3 tangential;  // tangential part of force, for the torques [N]
  Vec3 rolling;     // rolling torque on P [N m]
};

// One contact through the three sub-laws; xi and xi_r are advanced in place.
inline ContactOutput resolve_contact(const ContactParams& p, const ContactInput& c, double dt,
                                     Vec3& xi, Vec3& xi_r) {
  const double u_n = dot(c.u, c.n);
  const Vec3 u_t = c.u - u_n * c.n;
  const double s = std::sqrt(c.r_eff * c.delta);
  const double ms_root = std::sqrt(c.m_eff * s);
  const double fn = hertz_normal_force(p, s, c.delta, ms_root, u_n);
  const double normal_abs = std::fabs(fn);
  const double kt0 = mindlin_stiffness(p, s);
  ContactOutput out;
  out.tangential = mindlin_tangential_force(p, kt0, normal_abs, ms_root, c.n, u_t, dt, xi);
  out.rolling = rolling_torque(p, kt0, normal_abs, c.r_eff, c.n, c.dw, dt, xi_r);
  out.force = fn * c.n + out.tangential;
  return out;
}

// Elastic energy [J] of a contact of overlap delta > 0 and R* = r_eff: the Hertz normal part plus
// the sliding spring ((2/3) kt0) and the rolling spring (kt0) of its history h.
inline double contact_elastic_energy(const ContactParams& p, double r_eff, double delta,
                                     const ContactHistory& h) {
  const double s = std::sqrt(r_eff * delta);
  const double kt0 = mindlin_stiffness(p, s);
  return hertz_energy(p.e_star, s, delta) + 0.5 * mindlin_spring_stiffness(kt0) * norm2(h.xi) +
         0.5 * kt0 * norm2(h.xi_r);
}

}  // namespace repose::engine
