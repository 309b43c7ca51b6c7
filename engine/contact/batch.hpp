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
  // Spare rows past kCapacity of the rows the pair walk fills (slot, dx, dy, dz), which stores
  // eight at a time (engine/pair_walk.hpp).
  static constexpr int kSlack = 8;
  int size = 0;
  // Inputs.
  double dx[kCapacity + kSlack], dy[kCapacity + kSlack];  // x_P - x_I (minimum image) [m]
  double dz[kCapacity + kSlack];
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
  std::uint32_t slot[kCapacity + kSlack];
};

// Resolves contacts [0, b.size) of b with the particle-particle parameters p. Each contact's
// result depends only on its own lane; the lanes from b.size to the next multiple of 8 are
// overwritten.
void resolve_batch(const ContactParams& p, double dt, ContactBatch& b);

// What a particle-particle contact reads of each member, one 64-byte record per particle, so that
// a batch loads a member as one cache line: velocity [m/s], angular velocity [rad/s], radius [m],
// mass [kg]. DemSystem keeps one per particle beside its Particles.
struct alignas(64) PairMember {
  Vec3 v;
  Vec3 w;
  double r;
  double m;
};
static_assert(sizeof(PairMember) == 64, "a member's record is one cache line");

// Where a batch of neighbour-list slots finds its inputs: each particle's record, and per slot
// its first and second member and its springs (read, and written back advanced).
struct PairSources {
  const PairMember* member;
  const std::uint32_t* first;
  const std::uint32_t* partner;
  ContactHistory* springs;
};

// Resolves the slots b.slot[0, size) with the offsets b.dx, b.dy, b.dz that the caller filled
// (x_first - x_second [m]): fills b's other inputs from src, resolves them as resolve_batch does
// (the same bits), and stores the advanced springs back at their slots. b.size becomes size.
void resolve_slots(const ContactParams& p, double dt, const PairSources& src, int size,
                   ContactBatch& b);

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
