// The loops of resolve_batch and resolve_wall_batch, compiled once per instruction set by the files
// that include it (batch.cpp for the build's -march, batch_avx512.cpp for x86-64-v4). Internal
// linkage, so that each keeps its own copy; the geometry and the contact model it calls are all
// inlined into it. Not a public header.
#pragma once

#include <cstddef>

#include "engine/contact/batch.hpp"
#include "engine/contact/geometry.hpp"

namespace repose::engine {
namespace {

// Every contact is resolved by the loop's vector body, never by a remainder loop, which can
// round differently: a contact's result then depends neither on the batch around it nor on the
// instruction set. So the loop runs to a multiple of kLanes, the lanes past the batch's size
// repeating its last contact (their results are not used). kLanes is a multiple of every
// vector width the loop is built for.
constexpr int kLanes = 8;

static_assert(ContactBatch::kCapacity % kLanes == 0 && WallBatch::kCapacity % kLanes == 0);

inline int padded_size(int size) {
  return (size + kLanes - 1) / kLanes * kLanes;
}

template <std::size_t N>
void repeat_last_lane(double* const (&inputs)[N], int size) {
  if (size == 0) return;
  for (double* a : inputs) {
    for (int c = size; c < padded_size(size); ++c) a[c] = a[size - 1];
  }
}

// flatten: every call below is inlined, or the loop does not vectorise (GCC stops inlining
// resolve_contact once a file holds two loops of it).
[[gnu::flatten]] inline void resolve_batch_lanes(const ContactParams& params, double dt,
                                                 ContactBatch& b) {
  const ContactParams p = params;  // a local copy: the batch's stores cannot alias it
  double* const inputs[] = {b.dx,  b.dy,  b.dz,  b.rp,  b.ri,  b.mp, b.mi, b.vx, b.vy, b.vz, b.wpx,
                            b.wpy, b.wpz, b.wix, b.wiy, b.wiz, b.sx, b.sy, b.sz, b.rx, b.ry, b.rz};
  repeat_last_lane(inputs, b.size);
  const int size = padded_size(b.size);
  for (int c = 0; c < size; ++c) {
    const Vec3 wp{b.wpx[c], b.wpy[c], b.wpz[c]};
    const Vec3 wi{b.wix[c], b.wiy[c], b.wiz[c]};
    PairLevers levers;
    const ContactInput in =
        pair_contact(Vec3{b.dx[c], b.dy[c], b.dz[c]}, b.rp[c], b.ri[c], b.mp[c], b.mi[c],
                     Vec3{b.vx[c], b.vy[c], b.vz[c]}, wp, wi, levers);
    Vec3 xi{b.sx[c], b.sy[c], b.sz[c]};
    Vec3 xi_r{b.rx[c], b.ry[c], b.rz[c]};
    const ContactOutput o = resolve_contact(p, in, dt, xi, xi_r);
    const Vec3 arm_cross = cross(in.n, o.tangential);
    const Vec3 tp = torque_on_first(levers, arm_cross, o);
    const Vec3 ti = torque_on_second(levers, arm_cross, o);
    b.sx[c] = xi.x, b.sy[c] = xi.y, b.sz[c] = xi.z;
    b.rx[c] = xi_r.x, b.ry[c] = xi_r.y, b.rz[c] = xi_r.z;
    b.fx[c] = o.force.x, b.fy[c] = o.force.y, b.fz[c] = o.force.z;
    b.tpx[c] = tp.x, b.tpy[c] = tp.y, b.tpz[c] = tp.z;
    b.tix[c] = ti.x, b.tiy[c] = ti.y, b.tiz[c] = ti.z;
  }
}

// resolve_slots' gather, one member and spring at a time: rows [0, size) of b from src, and
// b.size = size.
inline void gather_slots_lanes(const PairSources& src, int size, ContactBatch& b) {
  for (int c = 0; c < size; ++c) {
    const std::uint32_t k = b.slot[c];
    const PairMember& p = src.member[src.first[k]];
    const PairMember& i = src.member[src.partner[k]];
    const ContactHistory& h = src.springs[k];
    b.rp[c] = p.r, b.ri[c] = i.r, b.mp[c] = p.m, b.mi[c] = i.m;
    b.vx[c] = p.v.x - i.v.x, b.vy[c] = p.v.y - i.v.y, b.vz[c] = p.v.z - i.v.z;
    b.wpx[c] = p.w.x, b.wpy[c] = p.w.y, b.wpz[c] = p.w.z;
    b.wix[c] = i.w.x, b.wiy[c] = i.w.y, b.wiz[c] = i.w.z;
    b.sx[c] = h.xi.x, b.sy[c] = h.xi.y, b.sz[c] = h.xi.z;
    b.rx[c] = h.xi_r.x, b.ry[c] = h.xi_r.y, b.rz[c] = h.xi_r.z;
  }
  b.size = size;
}

// And back: the springs of rows [0, b.size) to their slots.
inline void store_springs_lanes(const ContactBatch& b, ContactHistory* springs) {
  for (int c = 0; c < b.size; ++c) {
    ContactHistory& h = springs[b.slot[c]];
    h.xi = Vec3{b.sx[c], b.sy[c], b.sz[c]};
    h.xi_r = Vec3{b.rx[c], b.ry[c], b.rz[c]};
  }
}

[[gnu::flatten]] inline void resolve_wall_batch_lanes(const ContactParams& params, double dt,
                                                      double omega, WallBatch& b) {
  const ContactParams p = params;  // a local copy: the batch's stores cannot alias it
  double* const inputs[] = {b.nx, b.ny, b.nz, b.delta, b.px, b.py, b.pz, b.vx, b.vy, b.vz, b.wx,
                            b.wy, b.wz, b.r,  b.m,     b.sx, b.sy, b.sz, b.rx, b.ry, b.rz};
  repeat_last_lane(inputs, b.size);
  const int size = padded_size(b.size);
  for (int c = 0; c < size; ++c) {
    const WallGeometry g{Vec3{b.nx[c], b.ny[c], b.nz[c]}, b.delta[c]};
    Vec3 arm;
    const ContactInput in =
        wall_contact(g, Vec3{b.px[c], b.py[c], b.pz[c]}, Vec3{b.vx[c], b.vy[c], b.vz[c]},
                     Vec3{b.wx[c], b.wy[c], b.wz[c]}, b.r[c], b.m[c], omega, arm);
    Vec3 xi{b.sx[c], b.sy[c], b.sz[c]};
    Vec3 xi_r{b.rx[c], b.ry[c], b.rz[c]};
    const ContactOutput o = resolve_contact(p, in, dt, xi, xi_r);
    const Vec3 t = wall_torque(arm, o);
    b.sx[c] = xi.x, b.sy[c] = xi.y, b.sz[c] = xi.z;
    b.rx[c] = xi_r.x, b.ry[c] = xi_r.y, b.rz[c] = xi_r.z;
    b.fx[c] = o.force.x, b.fy[c] = o.force.y, b.fz[c] = o.force.z;
    b.tx[c] = t.x, b.ty[c] = t.y, b.tz[c] = t.z;
  }
}

}  // namespace
}  // namespace repose::engine
