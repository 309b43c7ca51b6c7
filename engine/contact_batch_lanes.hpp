// The loop of resolve_batch, compiled once per instruction set by the files that include it
// (contact_batch.cpp for the build's -march, contact_batch_avx512.cpp for x86-64-v4). Internal
// linkage, so that each keeps its own copy; the contact laws it calls are all inlined into it.
// Not a public header.
#pragma once

#include "engine/contact_batch.hpp"

namespace repose::engine {
namespace {

inline void resolve_batch_lanes(const PairParams& params, double dt, ContactBatch& b) {
  const PairParams p = params;  // a local copy: the batch's stores cannot alias it
  const int size = b.size;
  for (int c = 0; c < size; ++c) {
    const Vec3 d{b.dx[c], b.dy[c], b.dz[c]};
    const double rp = b.rp[c], ri = b.ri[c], rs = rp + ri;
    const double dist = std::sqrt(norm2(d));
    ContactInput in;
    in.n = (1.0 / dist) * d;
    in.delta = rs - dist;
    in.r_eff = rp * ri / rs;
    in.m_eff = b.mp[c] * b.mi[c] / (b.mp[c] + b.mi[c]);
    const Vec3 arm_p = -(rp - 0.5 * in.delta) * in.n;
    const Vec3 arm_i = (ri - 0.5 * in.delta) * in.n;
    const Vec3 wp{b.wpx[c], b.wpy[c], b.wpz[c]};
    const Vec3 wi{b.wix[c], b.wiy[c], b.wiz[c]};
    in.u = Vec3{b.vx[c], b.vy[c], b.vz[c]} + cross(wp, arm_p) - cross(wi, arm_i);
    in.dw = wp - wi;
    Vec3 xi{b.sx[c], b.sy[c], b.sz[c]};
    Vec3 xi_r{b.rx[c], b.ry[c], b.rz[c]};
    const ContactOutput o = resolve_contact(p, in, dt, xi, xi_r);
    const Vec3 tp = cross(arm_p, o.tangential) + o.rolling;
    const Vec3 ti = -cross(arm_i, o.tangential) - o.rolling;
    b.sx[c] = xi.x, b.sy[c] = xi.y, b.sz[c] = xi.z;
    b.rx[c] = xi_r.x, b.ry[c] = xi_r.y, b.rz[c] = xi_r.z;
    b.fx[c] = o.force.x, b.fy[c] = o.force.y, b.fz[c] = o.force.z;
    b.tpx[c] = tp.x, b.tpy[c] = tp.y, b.tpz[c] = tp.z;
    b.tix[c] = ti.x, b.tiy[c] = ti.y, b.tiz[c] = ti.z;
  }
}

}  // namespace
}  // namespace repose::engine
