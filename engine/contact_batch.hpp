// One contact through the three sub-models (normal, tangential, rolling), for a single contact
// (resolve_contact: walls) and for a batch of particle-particle contacts held in
// structure-of-arrays form (resolve_batch), which the compiler runs several lanes at a time.
// Both use the same laws of contact_laws.hpp. SI units. A ContactBatch is per-thread scratch of
// fixed capacity (no allocation); resolve_* are pure apart from the histories passed in.
#pragma once

#include <cstdint>

#include "engine/contact_laws.hpp"

namespace repose::engine {

// Everything one contact needs besides the pair's parameters.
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

inline ContactOutput resolve_contact(const PairParams& p, const ContactInput& c, double dt,
                                     Vec3& xi, Vec3& xi_r) {
  const double u_n = dot(c.u, c.n);
  const Vec3 u_t = c.u - u_n * c.n;
  const double s = std::sqrt(c.r_eff * c.delta);
  const double fn = hertz_normal_force(p, s, c.delta, c.m_eff, u_n);
  const double normal_abs = std::fabs(fn);
  const double kt0 = 8.0 * p.g_star * s;
  ContactOutput out;
  out.tangential = mindlin_tangential_force(p, kt0, normal_abs, c.m_eff, c.n, u_t, dt, xi);
  out.rolling = rolling_torque(p, kt0, normal_abs, c.r_eff, c.n, c.dw, dt, xi_r);
  out.force = fn * c.n + out.tangential;
  return out;
}

// Particle-particle contacts P = first member, I = second member of a list slot.
struct ContactBatch {
  static constexpr int kCapacity = 64;
  int size = 0;
  // Inputs.
  double dx[kCapacity], dy[kCapacity], dz[kCapacity];     // x_P - x_I (minimum image) [m]
  double rp[kCapacity], ri[kCapacity];                    // radii [m]
  double mp[kCapacity], mi[kCapacity];                    // masses [kg]
  double vx[kCapacity], vy[kCapacity], vz[kCapacity];     // v_P - v_I [m/s]
  double wpx[kCapacity], wpy[kCapacity], wpz[kCapacity];  // w_P [rad/s]
  double wix[kCapacity], wiy[kCapacity], wiz[kCapacity];  // w_I [rad/s]
  // History in, updated in place: tangential spring xi and rolling spring xi_r [m].
  double sx[kCapacity], sy[kCapacity], sz[kCapacity];
  double rx[kCapacity], ry[kCapacity], rz[kCapacity];
  // Outputs: force on P [N], torque on P and on I [N m].
  double fx[kCapacity], fy[kCapacity], fz[kCapacity];
  double tpx[kCapacity], tpy[kCapacity], tpz[kCapacity];
  double tix[kCapacity], tiy[kCapacity], tiz[kCapacity];
  // Bookkeeping for the caller: first and second member and list slot of each contact.
  std::uint32_t particle[kCapacity], partner[kCapacity], slot[kCapacity];
};

// Resolves contacts [0, b.size) of b with the particle-particle parameters p.
void resolve_batch(const PairParams& p, double dt, ContactBatch& b);

}  // namespace repose::engine
