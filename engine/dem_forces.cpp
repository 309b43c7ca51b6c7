// DemSystem's force evaluation: the pair pass (the walk of engine/pair_walk.hpp finds the
// touching pairs, resolved in batches by engine/contact/batch.hpp), then per block of particles
// the second-member shares, the wall contacts (batched per kind of wall), gravity and the
// closing half-kick.
#include <algorithm>
#include <utility>

#include "engine/block_schedule.hpp"
#include "engine/contact/batch.hpp"
#include "engine/contact/geometry.hpp"
#include "engine/dem_system.hpp"
#include "engine/pair_walk.hpp"

namespace repose::engine {

namespace {

// What a pair block's flush reads and writes besides its batch, as raw pointers copied into
// locals by flush_batch, so that the compiler keeps them in registers.
struct PairPassArrays {
  const PairMember* member;  // v, w, r and m of each particle, for the batches' gather
  Vec3* f;
  Vec3* t;
  ContactHistory* hist;
  PairShare* share;
  const std::uint32_t* partner;
  const std::uint32_t* share_offset;  // per slot: its transposed entry's byte offset in share
  const std::uint32_t* first;         // NeighborList::first_members()
  ContactParams params;
  double dt;
  std::size_t i1;  // the block's end: a second member before it is the block's own
};

// The pair walk's flush (engine/pair_walk.hpp): resolves the batch's first `size` contacts
// (rows with their slot and offset d; resolve_slots reads their members' records and springs
// and writes the springs back) and adds their shares: the first member's into f, t in slot
// order (only this block owns those particles), and so is the second member's when it lies in
// the block [.., i1); else it goes to the slot's transposed entry.
void flush_batch(void* context, ContactBatch& batch, int size) {
  const PairPassArrays& a = *static_cast<const PairPassArrays*>(context);
  Vec3* const f = a.f;
  Vec3* const t = a.t;
  PairShare* const share = a.share;
  const std::uint32_t* const partner = a.partner;
  const std::uint32_t* const share_offset = a.share_offset;
  const std::uint32_t* const first = a.first;
  const std::size_t i1 = a.i1;
  resolve_slots(a.params, a.dt, PairSources{a.member, first, partner, a.hist}, size, batch);
  for (int c = 0; c < size; ++c) {
    const std::uint32_t k = batch.slot[c];
    const std::uint32_t i = first[k], j = partner[k];
    const Vec3 fc{batch.fx[c], batch.fy[c], batch.fz[c]};
    const Vec3 tc{batch.tix[c], batch.tiy[c], batch.tiz[c]};
    f[i] += fc;
    t[i] += Vec3{batch.tpx[c], batch.tpy[c], batch.tpz[c]};
    if (j < i1) {
      f[j] -= fc;
      t[j] += tc;
    } else {
      PairShare& s = share_at(share, share_offset[k]);
      s.force = -fc;
      s.torque = tc;
    }
  }
}

}  // namespace

void DemSystem::compute_forces(double kick_h) {
  // The pair pass in blocks of pair_block_ first members, then the second-member pass in
  // blocks of kSecondPassBlock particles, in one parallel region: a second-pass block starts as
  // soon as the pair blocks that write its particles' forces and shares (and read their
  // velocities, which it kicks) are done, so no thread waits at the end of the pair pass for
  // another's last block. Every block depends only on its index, never on the thread that runs
  // it, so results are bit-identical for any thread count.
  const std::size_t n = p_.size();
  const std::size_t block = pair_block_;
  const std::size_t pair_blocks = (n + block - 1) / block;
  const std::uint32_t* const begin = list_.begins();
  const double slots = static_cast<double>(list_.pairs());
  // Each thread's share of the pair blocks holds its share of the slots (their work: equal runs
  // of particles can differ by 5 % in slots): the first block whose first slot lies at or past
  // part / nt of the slots.
  auto pair_share_begin = [&](std::size_t part, std::size_t nt) {
    if (part == nt) return pair_blocks;
    const double target = slots * static_cast<double>(part) / static_cast<double>(nt);
    std::size_t lo = 0, hi = pair_blocks;
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (static_cast<double>(begin[mid * block]) < target) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    return lo;
  };
  // The second pass's shares cover the same particles as the pair pass's.
  static_assert(1024 % kSecondPassBlock == 0);  // pair blocks are powers of two >= 1024
  const std::size_t per = block / kSecondPassBlock;
  const std::size_t second_blocks = (n + kSecondPassBlock - 1) / kSecondPassBlock;
  auto second_share_begin = [&](std::size_t part, std::size_t nt) {
    return std::min(second_blocks, pair_share_begin(part, nt) * per);
  };
  const std::uint32_t* const source = share_source_.data();
  auto needs = [source, per](std::size_t blk) {
    return std::pair<std::size_t, std::size_t>{source[blk], blk / per};
  };
  schedule_.run_chained(
      pair_blocks, pair_share_begin, [this](std::size_t blk) { pair_pass_block(blk); },
      second_share_begin, needs,
      [this, kick_h](std::size_t blk) { second_pass_block(blk, kick_h); });
}

void DemSystem::pair_pass_block(std::size_t blk) {
  // The block's pairs (those whose first member is in [i0, i1)): the walk tests each slot and
  // hands the touching ones to flush_batch, a batch at a time.
  const std::size_t n = p_.size();
  const std::size_t i0 = blk * pair_block_, i1 = std::min(n, i0 + pair_block_);
  PairPassArrays a;
  a.member = members_.data();
  a.f = p_.f.data(), a.t = p_.t.data();
  a.hist = list_.history().data();
  a.share = second_share_.data();
  a.partner = list_.partners(), a.share_offset = share_offset_.data();
  a.first = list_.first_members();
  a.params = table_.particle;
  a.dt = dt_;
  a.i1 = i1;
  PairWalkArrays walk;
  walk.x = p_.x.data(), walk.r = p_.r.data();
  walk.reach = reach_.data();
  walk.first = a.first, walk.partner = a.partner;
  walk.touching = touching_.data();
  walk.springs = a.hist;
  walk.share = a.share, walk.share_offset = a.share_offset;
  walk.periodic = walls_.periodic_axial;
  walk.period = walls_.length_m, walk.inv_period = inv_length_;
  std::fill(a.f + i0, a.f + i1, Vec3{});
  std::fill(a.t + i0, a.t + i1, Vec3{});
  ContactBatch batch;
  walk_pairs(walk, list_.begin(i0), list_.begin(i1), batch, flush_batch, &a);
}

void DemSystem::second_pass_block(std::size_t blk, double kick_h) {
  // The block's second-member shares of the pairs across pair-pass blocks (stored in
  // transposed order, so a block's are one contiguous run) added in slot order; then the
  // block's wall contacts, resolved as one batch per kind of wall; then per particle its walls
  // (cylinder, top plate, bottom plate), gravity and the closing half-kick. Every sum keeps that
  // order, so blocks give the same bits as particle after particle.
  const std::size_t n = p_.size();
  const double* const m = p_.m.data();
  const double* const inv_m = p_.inv_m.data();
  const double* const inv_i = p_.inv_i.data();
  Vec3* const v = p_.v.data();
  Vec3* const w = p_.w.data();
  Vec3* const f = p_.f.data();
  Vec3* const t = p_.t.data();
  const PairShare* const share = second_share_.data();
  const std::uint32_t* const second_begin = list_.second_begins();
  const std::uint32_t* const second_member = list_.second_members();
  const Vec3 g = gravity_;
  const bool kick = kick_h > 0.0;
  const double h = kick_h;
  const std::uint32_t* const candidates = wall_candidates_.data();
  const std::uint32_t* const candidate_begin = wall_candidate_begin_.data();
  const std::size_t i0 = blk * kSecondPassBlock, i1 = std::min(n, i0 + kSecondPassBlock);
  // The wall contacts first, of the block's particles that can reach a wall before the next
  // rebuild: their springs are the pass's one scattered read, so they are prefetched there and
  // loaded after the gather.
  WallBatch cylinder, plates;
  for (std::uint32_t c = candidate_begin[blk]; c < candidate_begin[blk + 1]; ++c)
    collect_wall_contacts(candidates[c], cylinder, plates);
  // The block's shares in transposed order, each added to its particle: one loop without a
  // per-particle exit (most particles have none), the same sums as particle after particle.
  for (std::uint32_t q = second_begin[i0]; q < second_begin[i1]; ++q) {
    const std::uint32_t j = second_member[q];
    f[j] += share[q].force;
    t[j] += share[q].torque;
  }
  if (cylinder.size > 0) resolve_wall_contacts(table_.cylinder, cylinder);
  if (plates.size > 0) resolve_wall_contacts(table_.end_wall, plates);
  int next_cylinder = 0, next_plate = 0;
  for (std::size_t i = i0; i < i1; ++i) {
    Vec3 fi = f[i], ti = t[i];
    if (next_cylinder < cylinder.size && cylinder.particle[next_cylinder] == i) {
      const int c = next_cylinder++;
      fi += Vec3{cylinder.fx[c], cylinder.fy[c], cylinder.fz[c]};
      ti += Vec3{cylinder.tx[c], cylinder.ty[c], cylinder.tz[c]};
    }
    while (next_plate < plates.size && plates.particle[next_plate] == i) {
      const int c = next_plate++;
      fi += Vec3{plates.fx[c], plates.fy[c], plates.fz[c]};
      ti += Vec3{plates.tx[c], plates.ty[c], plates.tz[c]};
    }
    fi += m[i] * g;
    f[i] = fi;
    t[i] = ti;
    if (kick) {
      v[i] += (h * inv_m[i]) * fi;
      w[i] += (h * inv_i[i]) * ti;
    }
  }
}

void DemSystem::collect_wall_contacts(std::size_t i, WallBatch& cylinder, WallBatch& plates) {
  const Vec3 xi = p_.x[i];
  const double ri = p_.r[i];
  std::uint8_t& touch = wall_touch_[i];
  const WallHistory& hist = wall_history_[i];
  // A wall history is cleared when its contact ends, not rewritten at every step without one.
  auto wall = [&](Wall kind, bool in_contact, const WallGeometry& g, WallBatch& b) {
    const int bit = 1 << kind;
    if (in_contact) {
      const int c = b.size++;
      const Vec3 vi = p_.v[i], wi = p_.w[i];
      __builtin_prefetch(&hist[kind]);
      b.nx[c] = g.n.x, b.ny[c] = g.n.y, b.nz[c] = g.n.z, b.delta[c] = g.delta;
      b.px[c] = xi.x, b.py[c] = xi.y, b.pz[c] = xi.z;
      b.vx[c] = vi.x, b.vy[c] = vi.y, b.vz[c] = vi.z;
      b.wx[c] = wi.x, b.wy[c] = wi.y, b.wz[c] = wi.z;
      b.r[c] = ri, b.m[c] = p_.m[i];
      b.particle[c] = static_cast<std::uint32_t>(i);
      b.wall[c] = static_cast<std::uint32_t>(kind);
      touch |= bit;
    } else if (touch & bit) {
      wall_history_[i][kind] = ContactHistory{};
      touch &= ~bit;
    }
  };
  // Within reach, rho > 0: the normal is defined. Only particles near a wall, or leaving one,
  // get further than these tests.
  if (walls_.cylinder) {
    const bool near = may_touch_cylinder(xi, ri, walls_.radius_m);
    if (near || (touch & (1 << kCylinder))) {
      const WallGeometry g = near ? cylinder_geometry(xi, ri, walls_.radius_m) : WallGeometry{};
      wall(kCylinder, near && g.delta > 0.0, g, cylinder);
    }
  }
  if (!walls_.periodic_axial) {
    const double half = 0.5 * walls_.length_m;
    const WallGeometry top = end_wall_geometry(xi, ri, half, 1.0);
    wall(kTopPlate, top.delta > 0.0, top, plates);
    const WallGeometry bottom = end_wall_geometry(xi, ri, half, -1.0);
    wall(kBottomPlate, bottom.delta > 0.0, bottom, plates);
  }
}

void DemSystem::resolve_wall_contacts(const ContactParams& params, WallBatch& b) {
  for (int c = 0; c < b.size; ++c) {
    const ContactHistory& h = wall_history_[b.particle[c]][b.wall[c]];
    b.sx[c] = h.xi.x, b.sy[c] = h.xi.y, b.sz[c] = h.xi.z;
    b.rx[c] = h.xi_r.x, b.ry[c] = h.xi_r.y, b.rz[c] = h.xi_r.z;
  }
  resolve_wall_batch(params, dt_, walls_.omega_rad_s, b);
  for (int c = 0; c < b.size; ++c) {
    ContactHistory& h = wall_history_[b.particle[c]][b.wall[c]];
    h.xi = Vec3{b.sx[c], b.sy[c], b.sz[c]};
    h.xi_r = Vec3{b.rx[c], b.ry[c], b.rz[c]};
  }
}

}  // namespace repose::engine
