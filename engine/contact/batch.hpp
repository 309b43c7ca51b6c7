// The loop drivers of contacts: a batch of particle-particle contacts (ContactBatch) or of one
// wall's contacts (WallBatch) held in structure-of-arrays form, resolved by the contact model
// (engine/contact/model.hpp) on the geometry of engine/contact/geometry.hpp, several lanes at a
// time. SI units. A batch is per-thread scratch of fixed capacity (no allocation); the resolve
// functions are pure apart from the batch.
#pragma once

#include <cstdint>

#include "engine/contact/params.hpp"

namespace repose::engine {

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
  // Bookkeeping for the caller: the list slot of each contact (its members are the list's).
  std::uint32_t slot[kCapacity];
};

// Resolves contacts [0, b.size) of b with the particle-particle parameters p. Each contact's
// result depends only on its own lane; the lanes from b.size to the next multiple of 8 are
// overwritten.
void resolve_batch(const ContactParams& p, double dt, ContactBatch& b);

// Contacts of particles P with a kinematic wall I rotating about +y at omega (the cylinder or an
// end plate), whose normal and overlap the caller found with geometry.hpp.
struct WallBatch {
  static constexpr int kCapacity = 256;
  int size = 0;
  // Inputs.
  double nx[kCapacity], ny[kCapacity], nz[kCapacity];  // unit normal from the wall into P
  double delta[kCapacity];                             // overlap [m], > 0
  double px[kCapacity], py[kCapacity], pz[kCapacity];  // x_P [m]
  double vx[kCapacity], vy[kCapacity], vz[kCapacity];  // v_P [m/s]
  double wx[kCapacity], wy[kCapacity], wz[kCapacity];  // w_P [rad/s]
  double r[kCapacity], m[kCapacity];                   // radius [m], mass [kg] of P
  // History in, updated in place: tangential spring xi and rolling spring xi_r [m].
  double sx[kCapacity], sy[kCapacity], sz[kCapacity];
  double rx[kCapacity], ry[kCapacity], rz[kCapacity];
  // Outputs: force [N] and torque [N m] on P.
  double fx[kCapacity], fy[kCapacity], fz[kCapacity];
  double tx[kCapacity], ty[kCapacity], tz[kCapacity];
  // Bookkeeping for the caller: the particle and which of its walls each contact is.
  std::uint32_t particle[kCapacity], wall[kCapacity];
};

// Resolves contacts [0, b.size) of b with the wall's parameters p and angular velocity omega
// [rad/s] about +y; its lanes as resolve_batch's.
void resolve_wall_batch(const ContactParams& p, double dt, double omega, WallBatch& b);

}  // namespace repose::engine
