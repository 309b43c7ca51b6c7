// The loops of resolve_batch and resolve_wall_batch, compiled once per instruction set by the files
// that include it (batch.cpp for the build's -march, batch_avx512.cpp for x86-64-v4). Internal
// linkage, so that each keeps its own copy; the geometry and the contact model it calls are all
// inlined into it. Not a public header.
#pragma once

#include "engine/contact/batch.hpp"
#include "engine/contact/geometry.hpp"

namespace repose::engine {
namespace {

// flatten: every call below is inlined, or the loop does not vectorise (GCC stops inlining
// resolve_contact once a file holds two loops of it).
[[gnu::flatten]] inline void resolve_batch_lanes(const ContactParams& params, double dt,
                                                 ContactBatch& b) {
  const ContactParams p = params;  // a local copy: the batch's stores cannot alias it
  const int size = b.size;
  for (int c = 0; c < size; ++c) {
    const Vec3 wp{b.wpx[c], b.wpy[c], b.wpz[c]};
    const Vec3 wi{b.wix[c], b.wiy[c], b.wiz[c]};
    Vec3 arm_p, arm_i;
    const ContactInput in =
        pair_contact(Vec3{b.dx[c], b.dy[c], b.dz[c]}, b.rp[c], b.ri[c], b.mp[c], b.mi[c],
                     Vec3{b.vx[c], b.vy[c], b.vz[c]}, wp, wi, arm_p, arm_i);
    Vec3 xi{b.sx[c], b.sy[c], b.sz[c]};
    Vec3 xi_r{b.rx[c], b.ry[c], b.rz[c]};
    const ContactOutput o = resolve_contact(p, in, dt, xi, xi_r);
    const Vec3 tp = torque_on_first(arm_p, o);
    const Vec3 ti = torque_on_second(arm_i, o);
    b.sx[c] = xi.x, b.sy[c] = xi.y, b.sz[c] = xi.z;
    b.rx[c] = xi_r.x, b.ry[c] = xi_r.y, b.rz[c] = xi_r.z;
    b.fx[c] = o.force.x, b.fy[c] = o.force.y, b.fz[c] = o.force.z;
    b.tpx[c] = tp.x, b.tpy[c] = tp.y, b.tpz[c] = tp.z;
    b.tix[c] = ti.x, b.tiy[c] = ti.y, b.tiz[c] = ti.z;
  }
}

[[gnu::flatten]] inline void resolve_wall_batch_lanes(const ContactParams& params, double dt,
                                                      double omega, WallBatch& b) {
  const ContactParams p = params;  // a local copy: the batch's stores cannot alias it
  const int size = b.size;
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
