// The batched contact loops (pairs and walls) against the single-contact laws, and their
// instruction-set variants against each other (they must agree bit for bit, or results would
// depend on the CPU).
#include "engine/contact/batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "engine/contact/batch_kernels.hpp"
#include "engine/contact/geometry.hpp"
#include "engine/contact/model.hpp"

namespace repose::engine {
namespace {

ContactParams paper_like_params() {
  ContactParams p;
  p.e_star = 1.12e6;
  p.g_star = 2.0e5;
  p.gamma_n = damping_ratio_from_restitution(0.5);
  p.gamma_t = p.gamma_n;
  p.mu_s = 0.8;
  p.mu_r = 0.35;
  return p;
}

// A batch of `size` overlapping pairs with random geometry, velocities and springs; the springs
// span sticking and slipping contacts (up to 1e-4 m against overlaps of up to 1e-4 m).
ContactBatch random_batch(int size, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), radius(1.2e-3, 3.4e-3);
  ContactBatch b;
  b.size = size;
  for (int c = 0; c < size; ++c) {
    b.rp[c] = radius(rng), b.ri[c] = radius(rng);
    b.mp[c] = 600.0 * 4.18879 * std::pow(b.rp[c], 3),
    b.mi[c] = 600.0 * 4.18879 * std::pow(b.ri[c], 3);
    const Vec3 dir{unit(rng), unit(rng), unit(rng)};
    const double dist = (b.rp[c] + b.ri[c]) * (1.0 - 0.03 * (0.5 + 0.5 * unit(rng)));
    const Vec3 d = (dist / norm(dir)) * dir;
    b.dx[c] = d.x, b.dy[c] = d.y, b.dz[c] = d.z;
    b.vx[c] = 0.2 * unit(rng), b.vy[c] = 0.2 * unit(rng), b.vz[c] = 0.2 * unit(rng);
    b.wpx[c] = 50 * unit(rng), b.wpy[c] = 50 * unit(rng), b.wpz[c] = 50 * unit(rng);
    b.wix[c] = 50 * unit(rng), b.wiy[c] = 50 * unit(rng), b.wiz[c] = 50 * unit(rng);
    b.sx[c] = 1e-4 * unit(rng), b.sy[c] = 1e-4 * unit(rng), b.sz[c] = 1e-4 * unit(rng);
    b.rx[c] = 1e-4 * unit(rng), b.ry[c] = 1e-4 * unit(rng), b.rz[c] = 1e-4 * unit(rng);
  }
  return b;
}

// Expects one lane of a batch (its force f, torque t on P and springs s, r after the call) to
// equal the single-contact law's output o, torque and springs xi, xi_r to 1e-12 relative.
void expect_lane_matches(int c, Vec3 f, Vec3 t, Vec3 s, Vec3 r, const ContactOutput& o, Vec3 torque,
                         Vec3 xi, Vec3 xi_r) {
  const double f_scale = norm(o.force), t_scale = norm(torque) + 1e-30;
  const double s_scale = norm(xi) + 1e-30, r_scale = norm(xi_r) + 1e-30;
  for (int k = 0; k < 3; ++k) {
    auto at = [k](Vec3 v) { return k == 0 ? v.x : (k == 1 ? v.y : v.z); };
    EXPECT_NEAR(at(f), at(o.force), 1e-12 * f_scale) << "lane " << c << ", component " << k;
    EXPECT_NEAR(at(t), at(torque), 1e-12 * t_scale) << "lane " << c << ", component " << k;
    EXPECT_NEAR(at(s), at(xi), 1e-12 * s_scale) << "lane " << c << ", component " << k;
    EXPECT_NEAR(at(r), at(xi_r), 1e-12 * r_scale) << "lane " << c << ", component " << k;
  }
}

TEST(ContactBatch, MatchesTheSingleContactLaws) {
  const ContactParams p = paper_like_params();
  const double dt = 2.4e-5;
  ContactBatch b = random_batch(ContactBatch::kCapacity, 7);
  const ContactBatch in = b;
  resolve_batch(p, dt, b);
  for (int c = 0; c < in.size; ++c) {
    const Vec3 d{in.dx[c], in.dy[c], in.dz[c]};
    const double rp = in.rp[c], ri = in.ri[c], dist = norm(d);
    ContactInput ci;
    ci.n = (1.0 / dist) * d;
    ci.delta = rp + ri - dist;
    ci.r_eff = rp * ri / (rp + ri);
    ci.m_eff = in.mp[c] * in.mi[c] / (in.mp[c] + in.mi[c]);
    const Vec3 arm_p = -(rp - 0.5 * ci.delta) * ci.n, arm_i = (ri - 0.5 * ci.delta) * ci.n;
    const Vec3 wp{in.wpx[c], in.wpy[c], in.wpz[c]}, wi{in.wix[c], in.wiy[c], in.wiz[c]};
    ci.u = Vec3{in.vx[c], in.vy[c], in.vz[c]} + cross(wp, arm_p) - cross(wi, arm_i);
    ci.dw = wp - wi;
    Vec3 xi{in.sx[c], in.sy[c], in.sz[c]}, xi_r{in.rx[c], in.ry[c], in.rz[c]};
    const ContactOutput o = resolve_contact(p, ci, dt, xi, xi_r);
    const Vec3 tp = cross(arm_p, o.tangential) + o.rolling;
    expect_lane_matches(c, {b.fx[c], b.fy[c], b.fz[c]}, {b.tpx[c], b.tpy[c], b.tpz[c]},
                        {b.sx[c], b.sy[c], b.sz[c]}, {b.rx[c], b.ry[c], b.rz[c]}, o, tp, xi, xi_r);
  }
}

// The pair pass cuts batches wherever they fill: a contact's result must not depend on the
// batch around it, its lane, or the batch's size (a remainder loop would round differently).
TEST(ContactBatch, AContactsResultDoesNotDependOnItsBatch) {
  const ContactParams p = paper_like_params();
  ContactBatch whole = random_batch(ContactBatch::kCapacity, 5);
  const ContactBatch in = whole;
  resolve_batch(p, 2.4e-5, whole);
  for (int from : {1, 7, 8, 13}) {
    for (int size : {1, 3, 8, 9, 20, ContactBatch::kCapacity - from}) {
      ContactBatch part;
      part.size = size;
      auto copy = [&](double* to, const double* of) {
        std::memcpy(to, of + from, sizeof(double) * static_cast<std::size_t>(size));
      };
      copy(part.dx, in.dx), copy(part.dy, in.dy), copy(part.dz, in.dz);
      copy(part.rp, in.rp), copy(part.ri, in.ri), copy(part.mp, in.mp), copy(part.mi, in.mi);
      copy(part.vx, in.vx), copy(part.vy, in.vy), copy(part.vz, in.vz);
      copy(part.wpx, in.wpx), copy(part.wpy, in.wpy), copy(part.wpz, in.wpz);
      copy(part.wix, in.wix), copy(part.wiy, in.wiy), copy(part.wiz, in.wiz);
      copy(part.sx, in.sx), copy(part.sy, in.sy), copy(part.sz, in.sz);
      copy(part.rx, in.rx), copy(part.ry, in.ry), copy(part.rz, in.rz);
      resolve_batch(p, 2.4e-5, part);
      for (int c = 0; c < size; ++c) {
        const int q = from + c;
        const double got[] = {part.fx[c],  part.fy[c],  part.fz[c],  part.tpx[c], part.tpy[c],
                              part.tpz[c], part.tix[c], part.tiy[c], part.tiz[c], part.sx[c],
                              part.sy[c],  part.sz[c],  part.rx[c],  part.ry[c],  part.rz[c]};
        const double want[] = {whole.fx[q],  whole.fy[q],  whole.fz[q],  whole.tpx[q], whole.tpy[q],
                               whole.tpz[q], whole.tix[q], whole.tiy[q], whole.tiz[q], whole.sx[q],
                               whole.sy[q],  whole.sz[q],  whole.rx[q],  whole.ry[q],  whole.rz[q]};
        EXPECT_EQ(std::memcmp(got, want, sizeof got), 0)
            << "contact " << q << " as lane " << c << " of " << size;
      }
    }
  }
}

TEST(ContactBatch, Avx512LoopAgreesBitForBitWithThePortableOne) {
#ifdef REPOSE_AVX512_KERNEL
  if (!avx512_kernel_available()) GTEST_SKIP() << "this CPU has no x86-64-v4";
  const ContactParams p = paper_like_params();
  for (int size : {ContactBatch::kCapacity, 61, 3}) {
    ContactBatch a = random_batch(size, 11 + static_cast<unsigned>(size));
    ContactBatch b = a;
    resolve_batch_portable(p, 2.4e-5, a);
    resolve_batch_avx512(p, 2.4e-5, b);
    EXPECT_EQ(std::memcmp(&a, &b, sizeof(ContactBatch)), 0) << "size " << size;
  }
#else
  GTEST_SKIP() << "this build has no AVX-512 loop (not x86-64, not optimised, or sanitized)";
#endif
}

// The inputs of resolve_slots: the members and springs behind a random batch's rows, laid out
// as a neighbour list holds them (slot c + 3 of `slots`; particle 2c is the first member, 2c + 1
// the second; the velocity difference is carried by the first member).
struct SlotFixture {
  std::vector<PairMember> members;
  std::vector<std::uint32_t> first, partner;
  std::vector<ContactHistory> springs;
  ContactBatch rows;  // slot and offset filled, the rest as the pair pass leaves it: stale
  PairSources sources() { return {members.data(), first.data(), partner.data(), springs.data()}; }
};

SlotFixture slot_fixture(const ContactBatch& in, int slots) {
  SlotFixture s;
  const int n = in.size;
  s.members.resize(2 * static_cast<std::size_t>(n));
  s.first.assign(static_cast<std::size_t>(slots), 0);
  s.partner.assign(static_cast<std::size_t>(slots), 1);
  s.springs.assign(static_cast<std::size_t>(slots), ContactHistory{{1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}});
  std::memset(static_cast<void*>(&s.rows), 0x5a, sizeof s.rows);  // stale rows: resolve_slots must overwrite them
  for (int c = 0; c < n; ++c) {
    const std::size_t k = static_cast<std::size_t>(c) + 3;
    const Vec3 wi{in.wix[c], in.wiy[c], in.wiz[c]};
    s.members[2 * c] = {Vec3{in.vx[c], in.vy[c], in.vz[c]}, Vec3{in.wpx[c], in.wpy[c], in.wpz[c]},
                        in.rp[c], in.mp[c]};
    s.members[2 * c + 1] = {Vec3{}, wi, in.ri[c], in.mi[c]};
    s.first[k] = static_cast<std::uint32_t>(2 * c);
    s.partner[k] = static_cast<std::uint32_t>(2 * c + 1);
    s.springs[k] = {{in.sx[c], in.sy[c], in.sz[c]}, {in.rx[c], in.ry[c], in.rz[c]}};
    s.rows.slot[c] = static_cast<std::uint32_t>(k);
    s.rows.dx[c] = in.dx[c], s.rows.dy[c] = in.dy[c], s.rows.dz[c] = in.dz[c];
  }
  return s;
}

// The outputs of rows [0, size): force, both torques (9 doubles per row, row by row).
std::vector<double> outputs(const ContactBatch& b) {
  std::vector<double> o;
  for (int c = 0; c < b.size; ++c)
    o.insert(o.end(), {b.fx[c], b.fy[c], b.fz[c], b.tpx[c], b.tpy[c], b.tpz[c], b.tix[c],
                       b.tiy[c], b.tiz[c]});
  return o;
}

// resolve_slots reads each row's members and springs where the list keeps them, gives the bits
// resolve_batch gives for the same inputs, and writes the advanced springs back to those slots
// and nowhere else; every size, so partial groups of eight lanes too.
TEST(ContactBatch, ResolvingSlotsGathersTheirInputsAndStoresTheirSprings) {
  const ContactParams p = paper_like_params();
  for (int size : {1, 3, 8, 13, 61, ContactBatch::kCapacity}) {
    ContactBatch want = random_batch(size, 23 + static_cast<unsigned>(size));
    SlotFixture s = slot_fixture(want, size + 5);
    resolve_batch(p, 2.4e-5, want);
    resolve_slots(p, 2.4e-5, s.sources(), size, s.rows);
    ASSERT_EQ(s.rows.size, size);
    EXPECT_EQ(outputs(s.rows), outputs(want)) << "size " << size;
    for (int k = 0; k < size + 5; ++k) {
      const ContactHistory& h = s.springs[static_cast<std::size_t>(k)];
      const int c = k - 3;
      const ContactHistory expected =
          c >= 0 && c < size ? ContactHistory{{want.sx[c], want.sy[c], want.sz[c]},
                                              {want.rx[c], want.ry[c], want.rz[c]}}
                             : ContactHistory{{1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}};
      EXPECT_EQ(std::memcmp(&h, &expected, sizeof h), 0) << "slot " << k << " of size " << size;
    }
  }
}

TEST(ContactBatch, Avx512SlotsAgreeBitForBitWithThePortableOnes) {
#ifdef REPOSE_AVX512_KERNEL
  if (!avx512_kernel_available()) GTEST_SKIP() << "this CPU has no x86-64-v4";
  const ContactParams p = paper_like_params();
  for (int size : {ContactBatch::kCapacity, 61, 9, 3}) {
    const ContactBatch in = random_batch(size, 31 + static_cast<unsigned>(size));
    SlotFixture a = slot_fixture(in, size + 5), b = slot_fixture(in, size + 5);
    resolve_slots_portable(p, 2.4e-5, a.sources(), size, a.rows);
    resolve_slots_avx512(p, 2.4e-5, b.sources(), size, b.rows);
    EXPECT_EQ(outputs(a.rows), outputs(b.rows)) << "size " << size;
    EXPECT_EQ(std::memcmp(a.springs.data(), b.springs.data(),
                          a.springs.size() * sizeof(ContactHistory)),
              0)
        << "size " << size;
  }
#else
  GTEST_SKIP() << "this build has no AVX-512 loop (not x86-64, not optimised, or sanitized)";
#endif
}

// A batch of `size` contacts of particles with the cylinder of radius 70 mm (or, with `plate`,
// the top plate at y = 90 mm), overlapping by up to 3 % of their radius, with random velocities
// and springs.
WallBatch random_wall_batch(int size, unsigned seed, bool plate) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), radius(1.2e-3, 3.4e-3);
  const double drum_radius = 0.07, half = 0.09;
  WallBatch b;
  b.size = size;
  for (int c = 0; c < size; ++c) {
    const double r = radius(rng), overlap = 0.03 * r * (0.5 + 0.5 * unit(rng));
    Vec3 x;
    WallGeometry g;
    if (plate) {
      x = Vec3{0.05 * unit(rng), half - r + overlap, 0.05 * unit(rng)};
      g = end_wall_geometry(x, r, half, 1.0);
    } else {
      const double phi = M_PI * unit(rng), rho = drum_radius - r + overlap;
      x = Vec3{rho * std::cos(phi), 0.08 * unit(rng), rho * std::sin(phi)};
      g = cylinder_geometry(x, r, drum_radius);
    }
    b.nx[c] = g.n.x, b.ny[c] = g.n.y, b.nz[c] = g.n.z, b.delta[c] = g.delta;
    b.px[c] = x.x, b.py[c] = x.y, b.pz[c] = x.z;
    b.vx[c] = 0.2 * unit(rng), b.vy[c] = 0.2 * unit(rng), b.vz[c] = 0.2 * unit(rng);
    b.wx[c] = 50 * unit(rng), b.wy[c] = 50 * unit(rng), b.wz[c] = 50 * unit(rng);
    b.r[c] = r, b.m[c] = 600.0 * 4.18879 * r * r * r;
    b.sx[c] = 1e-4 * unit(rng), b.sy[c] = 1e-4 * unit(rng), b.sz[c] = 1e-4 * unit(rng);
    b.rx[c] = 1e-4 * unit(rng), b.ry[c] = 1e-4 * unit(rng), b.rz[c] = 1e-4 * unit(rng);
  }
  return b;
}

TEST(WallBatch, MatchesTheSingleContactLaws) {
  // The cylinder's no-slip row and a frictionless plate, as the paper's drum has them.
  ContactParams cylinder = paper_like_params(), plate = paper_like_params();
  cylinder.sliding_no_slip = cylinder.rolling_no_slip = true;
  plate.mu_s = plate.mu_r = 0.0;
  const double dt = 2.4e-5, omega = 2.0;
  for (bool is_plate : {false, true}) {
    const ContactParams& p = is_plate ? plate : cylinder;
    WallBatch b = random_wall_batch(WallBatch::kCapacity, 5, is_plate);
    const WallBatch in = b;
    resolve_wall_batch(p, dt, omega, b);
    for (int c = 0; c < in.size; ++c) {
      const WallGeometry g{Vec3{in.nx[c], in.ny[c], in.nz[c]}, in.delta[c]};
      Vec3 arm;
      const ContactInput ci =
          wall_contact(g, Vec3{in.px[c], in.py[c], in.pz[c]}, Vec3{in.vx[c], in.vy[c], in.vz[c]},
                       Vec3{in.wx[c], in.wy[c], in.wz[c]}, in.r[c], in.m[c], omega, arm);
      Vec3 xi{in.sx[c], in.sy[c], in.sz[c]}, xi_r{in.rx[c], in.ry[c], in.rz[c]};
      const ContactOutput o = resolve_contact(p, ci, dt, xi, xi_r);
      const Vec3 t = wall_torque(arm, o);
      expect_lane_matches(c, {b.fx[c], b.fy[c], b.fz[c]}, {b.tx[c], b.ty[c], b.tz[c]},
                          {b.sx[c], b.sy[c], b.sz[c]}, {b.rx[c], b.ry[c], b.rz[c]}, o, t, xi, xi_r);
    }
  }
}

TEST(WallBatch, Avx512LoopAgreesBitForBitWithThePortableOne) {
#ifdef REPOSE_AVX512_KERNEL
  if (!avx512_kernel_available()) GTEST_SKIP() << "this CPU has no x86-64-v4";
  ContactParams cylinder = paper_like_params();
  cylinder.sliding_no_slip = cylinder.rolling_no_slip = true;
  for (int size : {WallBatch::kCapacity, 29, 1}) {
    for (bool is_plate : {false, true}) {
      WallBatch a = random_wall_batch(size, 3 + static_cast<unsigned>(size), is_plate);
      WallBatch b = a;
      const ContactParams p = is_plate ? paper_like_params() : cylinder;
      resolve_wall_batch_portable(p, 2.4e-5, 1.5, a);
      resolve_wall_batch_avx512(p, 2.4e-5, 1.5, b);
      EXPECT_EQ(std::memcmp(&a, &b, sizeof(WallBatch)), 0) << "size " << size;
    }
  }
#else
  GTEST_SKIP() << "this build has no AVX-512 loop (not x86-64, not optimised, or sanitized)";
#endif
}

}  // namespace
}  // namespace repose::engine
