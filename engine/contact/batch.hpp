// The loop driver of particle-particle contacts: a batch held in structure-of-arrays form,
// resolved by the contact model (engine/contact/model.hpp) on the geometry of
// engine/contact/geometry.hpp, several lanes at a time. SI units. A ContactBatch is per-thread
// scratch of fixed capacity (no allocation); resolve_batch is pure apart from the batch.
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
  // Bookkeeping for the caller: first and second member and list slot of each contact.
  std::uint32_t particle[kCapacity], partner[kCapacity], slot[kCapacity];
};

// Resolves contacts [0, b.size) of b with the particle-particle parameters p.
void resolve_batch(const ContactParams& p, double dt, ContactBatch& b);

}  // namespace repose::engine
