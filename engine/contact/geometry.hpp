// Contact geometry, one helper per kind of contact (docs/contact-model.md §1): a particle pair,
// the drum's cylinder and its two end plates. Each gives a contact's normal and overlap and, for
// a touching one, the ContactInput resolve_contact takes plus the lever arms that turn its force
// into torques. SI units; the drum axis is y through the origin, walls rotate about +y.
// Pure inline functions; thread-safe.
#pragma once

#include <cmath>

#include "engine/contact/model.hpp"

namespace repose::engine {

// ---- Particle pairs: P and I, d = x_P - x_I (the minimum image when periodic) [m].

// The axial offset dy [m] wrapped to the nearest image of a period [m] (inv_period = 1/period).
// The nearest whole number of periods is rounded by adding and subtracting 1.5 * 2^52 (to
// nearest, ties to even, as nearbyint does, for |dy| < 2^51 periods), which unlike nearbyint
// lets a loop over offsets vectorise. The fused multiply-adds are written out, so that every
// compiler and the pair walk's vector build (engine/pair_walk_avx512.cpp) round alike.
inline double nearest_image(double dy, double period, double inv_period) {
  constexpr double kRound = 6755399441055744.0;
  const double periods = std::fma(dy, inv_period, kRound) - kRound;
  return std::fma(-period, periods, dy);
}

// True when the spheres overlap; the test of the loops over every neighbour (no square root).
// |d|^2 with its fused multiply-adds written out, as nearest_image's.
inline bool spheres_touch(Vec3 d, double rp, double ri) {
  const double rs = rp + ri;
  return std::fma(d.z, d.z, std::fma(d.x, d.x, d.y * d.y)) < rs * rs;
}

struct PairGeometry {
  Vec3 n;        // unit normal from I towards P
  double delta;  // overlap r_P + r_I - |d| [m]; touching when > 0
  double r_eff;  // R* = r_P r_I / (r_P + r_I) [m]
};

inline PairGeometry pair_geometry(Vec3 d, double rp, double ri) {
  const double rs = rp + ri;
  const double dist = std::sqrt(norm2(d));
  return {(1.0 / dist) * d, rs - dist, rp * ri / rs};
}

// The lever arms of a pair contact: from x_P to the contact point (mid-overlap) -p n, from x_I
// +i n [m]. Scalars, so that torques take one cross product with n for both members.
struct PairLevers {
  double p;  // r_P - delta / 2
  double i;  // r_I - delta / 2
};

// The ContactInput of a touching pair with masses mp, mi [kg], relative velocity dv = v_P - v_I
// [m/s] and spins wp, wi [rad/s]; levers is set to the pair's lever arms.
// (pair_geometry's three quotients, 1 / |d|, 1 / (r_P + r_I) and 1 / (m_P + m_I), come from one
// division: each operation counts in the loops over contacts.)
inline ContactInput pair_contact(Vec3 d, double rp, double ri, double mp, double mi, Vec3 dv,
                                 Vec3 wp, Vec3 wi, PairLevers& levers) {
  const double rs = rp + ri, ms = mp + mi;
  const double dist = std::sqrt(norm2(d));
  const double inv = 1.0 / (dist * rs * ms);
  ContactInput in;
  in.n = (rs * ms * inv) * d;
  in.delta = rs - dist;
  in.r_eff = rp * ri * (dist * ms * inv);
  in.m_eff = mp * mi * (dist * rs * inv);
  levers.p = rp - 0.5 * in.delta;
  levers.i = ri - 0.5 * in.delta;
  // w_P x arm_P - w_I x arm_I with arm_P = -p n, arm_I = i n: n x (p w_P + i w_I).
  in.u = dv + cross(in.n, levers.p * wp + levers.i * wi);
  in.dw = wp - wi;
  return in;
}

// Torques [N m] of a resolved pair contact on P and on I: arm x F_t plus or minus the rolling
// torque, with both arms along n (c = n x F_t).
inline Vec3 torque_on_first(const PairLevers& levers, Vec3 c, const ContactOutput& o) {
  return o.rolling - levers.p * c;
}
inline Vec3 torque_on_second(const PairLevers& levers, Vec3 c, const ContactOutput& o) {
  return -(levers.i * c) - o.rolling;
}

// ---- Walls: P a particle at x of radius r, I a kinematic wall (infinite mass, radius of
// curvature ignored: R* = r, m* = m).

struct WallGeometry {
  Vec3 n;        // unit normal from the wall into the particle
  double delta;  // overlap [m]; touching when > 0
};

// Velocity [m/s] of a point c of a wall rotating at omega [rad/s] about +y through the origin.
inline Vec3 wall_velocity(double omega, Vec3 c) {
  return {omega * c.z, 0.0, -omega * c.x};
}

// The cylinder of radius R about y. Only a particle with rho^2 > (R - r)^2 can touch it: the
// test of the loops over every particle (no square root).
inline bool may_touch_cylinder(Vec3 x, double r, double drum_radius) {
  const double reach = drum_radius - r;
  return x.x * x.x + x.z * x.z > reach * reach;
}
// The normal points towards the axis; delta = r - (R - rho). Needs rho > 0.
inline WallGeometry cylinder_geometry(Vec3 x, double r, double drum_radius) {
  const double rho = std::sqrt(x.x * x.x + x.z * x.z);
  return {Vec3{-x.x / rho, 0.0, -x.z / rho}, r - (drum_radius - rho)};
}

// The end plate at y = side * half: side = +1 the top plate (normal -y), -1 the bottom one.
inline WallGeometry end_wall_geometry(Vec3 x, double r, double half, double side) {
  return {Vec3{0.0, -side, 0.0}, r - (half - side * x.y)};
}

// The ContactInput of a touching wall contact of a particle with velocity v [m/s], spin w [rad/s]
// and mass m [kg]; arm is set to the lever arm from x to the contact point (mid-overlap) [m].
inline ContactInput wall_contact(const WallGeometry& g, Vec3 x, Vec3 v, Vec3 w, double r, double m,
                                 double omega, Vec3& arm) {
  ContactInput in;
  in.n = g.n;
  in.delta = g.delta;
  in.r_eff = r;
  in.m_eff = m;
  arm = -(r - 0.5 * in.delta) * in.n;
  in.u = v + cross(w, arm) - wall_velocity(omega, x + arm);
  in.dw = w - Vec3{0.0, omega, 0.0};
  return in;
}

// Torque [N m] of a resolved wall contact on the particle, from its lever arm.
inline Vec3 wall_torque(Vec3 arm, const ContactOutput& o) {
  return cross(arm, o.tangential) + o.rolling;
}

}  // namespace repose::engine
