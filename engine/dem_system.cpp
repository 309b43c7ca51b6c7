#include "engine/dem_system.hpp"

#include <algorithm>
#include <cmath>

#include "engine/contact_batch.hpp"

namespace repose::engine {
namespace {

// Velocity of a point c of a wall rotating at omega about +y through the origin.
inline Vec3 wall_velocity(double omega, Vec3 c) {
  return {omega * c.z, 0.0, -omega * c.x};
}

// The axial offset dy [m] wrapped to the nearest image of a period [m] (inv_period = 1/period).
inline double nearest_image(double dy, double period, double inv_period) {
  return dy - period * std::nearbyint(dy * inv_period);
}

}  // namespace

DemSystem::DemSystem(const DrumWalls& walls, const ContactTable& table, Vec3 gravity, double dt,
                     double skin, int threads)
    : walls_(walls),
      table_(table),
      gravity_(gravity),
      dt_(dt),
      skin_(skin),
      inv_length_(1.0 / walls.length_m),
      threads_(threads < 1 ? 1 : threads) {}

void DemSystem::add_particle(Vec3 x, double radius, double density, Vec3 v, Vec3 w) {
  p_.add(x, radius, density, v, w);
  cylinder_history_.push_back({});
  plate_history_.push_back({});
  plate_history_.push_back({});
  wall_touch_.push_back(0);
}

CellGridBox DemSystem::grid_box() const {
  // The particles' bounding box (cells beyond it would stay empty); the full period in y when
  // periodic, so that cells wrap.
  CellGridBox box;
  box.lo = {1e300, 1e300, 1e300};
  box.hi = {-1e300, -1e300, -1e300};
  for (const Vec3& x : p_.x) {
    box.lo = {std::min(box.lo.x, x.x), std::min(box.lo.y, x.y), std::min(box.lo.z, x.z)};
    box.hi = {std::max(box.hi.x, x.x), std::max(box.hi.y, x.y), std::max(box.hi.z, x.z)};
  }
  if (p_.x.empty()) box.lo = box.hi = Vec3{};
  box.hi = box.hi + Vec3{1e-9, 1e-9, 1e-9};
  box.periodic_y = walls_.periodic_axial;
  if (box.periodic_y) {
    box.lo.y = -0.5 * walls_.length_m;
    box.hi.y = 0.5 * walls_.length_m;
  }
  return box;
}

Vec3 DemSystem::pair_offset(Vec3 xi, Vec3 xj) const {
  Vec3 d = xi - xj;
  if (walls_.periodic_axial) d.y = nearest_image(d.y, walls_.length_m, inv_length_);
  return d;
}

void DemSystem::initialise() {
  rebuild();
  compute_forces(0.0);
}

void DemSystem::sort_spatially() {
  const std::size_t n = p_.size();
  if (n == 0) return;
  const CellGridBox box = grid_box();
  double r_max = 0.0;
  for (double r : p_.r) r_max = std::max(r_max, r);
  const double cell = 2.0 * r_max + skin_;
  // Cells in order of the longest axis first, so that one layer of cells across it holds as few
  // particles as possible: a particle's neighbours then lie within about a layer of it in memory.
  const double lo[3] = {box.lo.x, box.lo.y, box.lo.z};
  const double extent[3] = {box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z};
  int axis[3] = {0, 1, 2};
  std::stable_sort(axis, axis + 3, [&](int a, int b) { return extent[a] > extent[b]; });
  auto cells = [&](double e) { return std::max(1.0, std::floor(e / cell)); };
  const double n_mid = cells(extent[axis[1]]), n_minor = cells(extent[axis[2]]);
  auto index = [&](double v, int a, double count) {
    return std::clamp(std::floor((v - lo[a]) / cell), 0.0, count - 1.0);
  };
  std::vector<double> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double c[3] = {p_.x[i].x, p_.x[i].y, p_.x[i].z};
    key[i] =
        (index(c[axis[0]], axis[0], 1e9) * n_mid + index(c[axis[1]], axis[1], n_mid)) * n_minor +
        index(c[axis[2]], axis[2], n_minor);
  }
  std::vector<std::uint32_t> old_of_new(n), new_of_old(n);
  for (std::size_t i = 0; i < n; ++i) old_of_new[i] = static_cast<std::uint32_t>(i);
  std::stable_sort(old_of_new.begin(), old_of_new.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  for (std::size_t k = 0; k < n; ++k) new_of_old[old_of_new[k]] = static_cast<std::uint32_t>(k);

  p_.permute(old_of_new);
  reorder(cylinder_history_, old_of_new);
  reorder(wall_touch_, old_of_new);
  std::vector<ContactHistory> plates(plate_history_.size());
  for (std::size_t k = 0; k < n; ++k) {
    plates[2 * k] = plate_history_[2 * old_of_new[k]];
    plates[2 * k + 1] = plate_history_[2 * old_of_new[k] + 1];
  }
  plate_history_.swap(plates);
  list_.renumber(new_of_old);
}

void DemSystem::rebuild() {
  if (walls_.periodic_axial) {
    const double len = walls_.length_m;
    for (Vec3& x : p_.x) x.y -= len * std::floor(x.y / len + 0.5);
  }
  if (sort_every_ > 0 && rebuilds_ % sort_every_ == 0) sort_spatially();
  list_.build(p_.x, p_.r, grid_box(), skin_, threads_);
  x_at_build_ = p_.x;
  // A slot with a carried spring was touching at the last evaluation (a touching contact with
  // zero springs has nothing to clear). Second-member shares are zero except behind a contact,
  // so the gather reads them without a flag.
  const std::vector<ContactHistory>& hist = list_.history();
  touching_.resize(list_.pairs());
  for (std::size_t k = 0; k < hist.size(); ++k) {
    const ContactHistory& h = hist[k];
    touching_[k] = norm2(h.xi) + norm2(h.xi_r) > 0.0 ? 1 : 0;
  }
  second_share_.assign(list_.pairs(), PairShare{});
  ++rebuilds_;
}

bool DemSystem::needs_rebuild() const {
  // A pair outside the list was at least r_i + r_j + skin apart at the build, so it can touch
  // only once |dx_i| + |dx_j| > skin: the two largest displacements decide.
  double first = 0.0, second = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const double d2 = norm2(p_.x[i] - x_at_build_[i]);
    if (d2 > first) {
      second = first;
      first = d2;
    } else if (d2 > second) {
      second = d2;
    }
  }
  return std::sqrt(first) + std::sqrt(second) > skin_;
}

void DemSystem::step() {
  const std::size_t n = p_.size();
  const double h = 0.5 * dt_;
  Vec3* x = p_.x.data();
  Vec3* v = p_.v.data();
  Vec3* w = p_.w.data();
  const Vec3* f = p_.f.data();
  const Vec3* t = p_.t.data();
  const double* inv_m = p_.inv_m.data();
  const double* inv_i = p_.inv_i.data();
  const Vec3* x0 = x_at_build_.data();
  double max_disp2 = 0.0;
#pragma omp parallel for schedule(static) num_threads(threads_) reduction(max : max_disp2)
  for (std::size_t i = 0; i < n; ++i) {
    v[i] += (h * inv_m[i]) * f[i];
    w[i] += (h * inv_i[i]) * t[i];
    x[i] += dt_ * v[i];
    max_disp2 = std::max(max_disp2, norm2(x[i] - x0[i]));
  }
  if (4.0 * max_disp2 > skin_ * skin_ && needs_rebuild()) rebuild();
  compute_forces(h);
  time_ += dt_;
  ++steps_;
}

void DemSystem::compute_forces(double kick_h) {
  pair_pass();
  second_member_pass(kick_h);
}

namespace {

// Everything the pair pass reads and writes, as raw pointers copied into locals by pair_block,
// so that the compiler keeps them in registers (stores through the byte-sized touching flags
// may alias anything reached through memory).
struct PairPassArrays {
  const Vec3* x;
  const Vec3* v;
  const Vec3* w;
  const double* r;
  const double* m;
  Vec3* f;
  Vec3* t;
  ContactHistory* hist;
  PairShare* share;
  std::uint8_t* touching;
  const std::uint32_t* begin;
  const std::uint32_t* partner;
  const std::uint32_t* entry;
  PairParams params;
  double dt;
  double period;      // axial period [m] when kPeriodic
  double inv_period;  // its inverse [1/m]
};

// The pairs whose first member is in [i0, i1): each touching one goes to a batch, which is
// resolved several contacts at a time when full. The first member's share is summed into f, t
// in slot order (only this block owns those particles); the second member's share goes to the
// slot's transposed entry. Slots not in contact write only a batch row, which the next one
// overwrites, unless the contact has just broken.
template <bool kPeriodic>
void pair_block(const PairPassArrays& a, std::size_t i0, std::size_t i1) {
  const Vec3* const x = a.x;
  const Vec3* const v = a.v;
  const Vec3* const w = a.w;
  const double* const r = a.r;
  const double* const m = a.m;
  Vec3* const f = a.f;
  Vec3* const t = a.t;
  ContactHistory* const hist = a.hist;
  PairShare* const share = a.share;
  std::uint8_t* const touching = a.touching;
  const std::uint32_t* const begin = a.begin;
  const std::uint32_t* const partner = a.partner;
  const std::uint32_t* const entry = a.entry;
  const PairParams pp = a.params;
  const double dt = a.dt, period = a.period, inv_period = a.inv_period;

  ContactBatch batch;
  int size = 0;
  auto flush = [&] {
    for (int c = 0; c < size; ++c) {
      const std::uint32_t i = batch.particle[c], j = batch.partner[c], k = batch.slot[c];
      batch.rp[c] = r[i], batch.ri[c] = r[j];
      batch.mp[c] = m[i], batch.mi[c] = m[j];
      const Vec3 dv = v[i] - v[j];
      batch.vx[c] = dv.x, batch.vy[c] = dv.y, batch.vz[c] = dv.z;
      batch.wpx[c] = w[i].x, batch.wpy[c] = w[i].y, batch.wpz[c] = w[i].z;
      batch.wix[c] = w[j].x, batch.wiy[c] = w[j].y, batch.wiz[c] = w[j].z;
      const ContactHistory& h = hist[k];
      batch.sx[c] = h.xi.x, batch.sy[c] = h.xi.y, batch.sz[c] = h.xi.z;
      batch.rx[c] = h.xi_r.x, batch.ry[c] = h.xi_r.y, batch.rz[c] = h.xi_r.z;
    }
    batch.size = size;
    resolve_batch(pp, dt, batch);
    for (int c = 0; c < size; ++c) {
      const std::uint32_t i = batch.particle[c], k = batch.slot[c];
      f[i] += Vec3{batch.fx[c], batch.fy[c], batch.fz[c]};
      t[i] += Vec3{batch.tpx[c], batch.tpy[c], batch.tpz[c]};
      PairShare& s = share[entry[k]];
      s.force = -Vec3{batch.fx[c], batch.fy[c], batch.fz[c]};
      s.torque = Vec3{batch.tix[c], batch.tiy[c], batch.tiz[c]};
      hist[k].xi = Vec3{batch.sx[c], batch.sy[c], batch.sz[c]};
      hist[k].xi_r = Vec3{batch.rx[c], batch.ry[c], batch.rz[c]};
    }
    size = 0;
  };
  for (std::size_t i = i0; i < i1; ++i) {
    f[i] = Vec3{};
    t[i] = Vec3{};
    const Vec3 xi = x[i];
    const double ri = r[i];
    const std::uint32_t k_end = begin[i + 1];
    for (std::uint32_t k = begin[i]; k < k_end; ++k) {
      const std::uint32_t j = partner[k];
      Vec3 d = xi - x[j];
      if constexpr (kPeriodic) d.y = nearest_image(d.y, period, inv_period);
      const double rs = ri + r[j];
      int in = norm2(d) < rs * rs ? 1 : 0;
      // Opaque to the optimiser: without this it turns the test into a jump on the comparison,
      // which mispredicts on about a third of the slots.
      asm("" : "+r"(in));
      if (in != touching[k]) [[unlikely]] {  // contact made or broken
        touching[k] = static_cast<std::uint8_t>(in);
        if (in == 0) {
          hist[k] = ContactHistory{};
          share[entry[k]] = PairShare{};
        }
      }
      // Every slot is written to the next batch row; only a touching one advances the row, so
      // the contact test does not branch.
      batch.particle[size] = static_cast<std::uint32_t>(i);
      batch.partner[size] = j;
      batch.slot[size] = k;
      batch.dx[size] = d.x, batch.dy[size] = d.y, batch.dz[size] = d.z;
      // The flush reads a touching slot's springs and writes its share, which lies far from the
      // slots around it (transposed order): start both now, for every slot.
      __builtin_prefetch(&hist[k]), __builtin_prefetch(&share[entry[k]], 1);
      size += in;
      if (size == ContactBatch::kCapacity) flush();
    }
  }
  flush();
}

}  // namespace

void DemSystem::pair_pass() {
  const std::size_t n = p_.size();
  PairPassArrays a;
  a.x = p_.x.data(), a.v = p_.v.data(), a.w = p_.w.data();
  a.r = p_.r.data(), a.m = p_.m.data();
  a.f = p_.f.data(), a.t = p_.t.data();
  a.hist = list_.history().data();
  a.share = second_share_.data();
  a.touching = touching_.data();
  a.begin = list_.begins(), a.partner = list_.partners(), a.entry = list_.transposed_entries();
  a.params = table_.particle;
  a.dt = dt_;
  a.period = walls_.length_m, a.inv_period = inv_length_;
  const bool periodic = walls_.periodic_axial;
  // Blocks of kBlock first members. A batch depends only on its block, never on the thread that
  // runs it, so results are bit-identical for any thread count.
  constexpr std::size_t kBlock = 16;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    const std::size_t i0 = blk * kBlock, i1 = std::min(n, i0 + kBlock);
    if (periodic) {
      pair_block<true>(a, i0, i1);
    } else {
      pair_block<false>(a, i0, i1);
    }
  }
}

void DemSystem::second_member_pass(double kick_h) {
  // Gathers second-member shares (stored in transposed order, so each particle reads a
  // contiguous run) in slot order, then walls (only for the few particles near one, or leaving
  // one) and gravity, then the closing half-kick.
  const std::size_t n = p_.size();
  const Vec3* const x = p_.x.data();
  const double* const r = p_.r.data();
  const double* const m = p_.m.data();
  const double* const inv_m = p_.inv_m.data();
  const double* const inv_i = p_.inv_i.data();
  Vec3* const v = p_.v.data();
  Vec3* const w = p_.w.data();
  Vec3* const f = p_.f.data();
  Vec3* const t = p_.t.data();
  const PairShare* const share = second_share_.data();
  const std::uint32_t* const second_begin = list_.second_begins();
  const std::uint8_t* const wall_touch = wall_touch_.data();
  const double radius = walls_.radius_m;
  const double half = 0.5 * walls_.length_m;
  const bool cylinder = walls_.cylinder;
  const bool plates = !walls_.periodic_axial;
  const Vec3 g = gravity_;
  const bool kick = kick_h > 0.0;
  const double h = kick_h;
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 fi = f[i], ti = t[i];
    const std::uint32_t q_end = second_begin[i + 1];
    for (std::uint32_t q = second_begin[i]; q < q_end; ++q) {
      fi += share[q].force;
      ti += share[q].torque;
    }
    const Vec3 xi = x[i];
    const double ri = r[i];
    const double reach = radius - ri;
    const bool near_cylinder = cylinder && xi.x * xi.x + xi.z * xi.z > reach * reach;
    const bool near_plate = plates && (ri - (half - xi.y) > 0.0 || ri - (xi.y + half) > 0.0);
    if (near_cylinder || near_plate || wall_touch[i] != 0) wall_forces(i, fi, ti);
    fi += m[i] * g;
    f[i] = fi;
    t[i] = ti;
    if (kick) {
      v[i] += (h * inv_m[i]) * fi;
      w[i] += (h * inv_i[i]) * ti;
    }
  }
}

void DemSystem::wall_forces(std::size_t i, Vec3& fi, Vec3& ti) {
  const Vec3 xi = p_.x[i];
  const Vec3 vi = p_.v[i];
  const Vec3 wi = p_.w[i];
  const double ri = p_.r[i];
  const double mi = p_.m[i];
  const double omega = walls_.omega_rad_s;
  std::uint8_t& touch = wall_touch_[i];
  auto wall_contact = [&](const PairParams& p, Vec3 n, double delta, ContactHistory& h) {
    ContactInput c;
    c.n = n;
    c.delta = delta;
    c.r_eff = ri;
    c.m_eff = mi;
    const Vec3 arm = -(ri - 0.5 * delta) * n;
    c.u = vi + cross(wi, arm) - wall_velocity(omega, xi + arm);
    c.dw = wi - Vec3{0.0, omega, 0.0};
    const ContactOutput o = resolve_contact(p, c, dt_, h.xi, h.xi_r);
    fi += o.force;
    ti += cross(arm, o.tangential) + o.rolling;
  };
  // A wall history is cleared when its contact ends, not rewritten at every step without one.
  auto wall = [&](bool in_contact, int bit, const PairParams& p, Vec3 n, double delta,
                  ContactHistory& h) {
    if (in_contact) {
      wall_contact(p, n, delta, h);
      touch |= bit;
    } else if (touch & bit) {
      h = ContactHistory{};
      touch &= ~bit;
    }
  };
  if (walls_.cylinder) {
    const double radius = walls_.radius_m;
    const double rho2 = xi.x * xi.x + xi.z * xi.z;
    const double reach = radius - ri;
    ContactHistory& h = cylinder_history_[i];
    if (rho2 > reach * reach) {
      const double rho = std::sqrt(rho2);
      const double delta = ri - (radius - rho);
      wall(delta > 0.0 && rho > 0.0, 1, table_.cylinder, Vec3{-xi.x / rho, 0.0, -xi.z / rho}, delta,
           h);
    } else {
      wall(false, 1, table_.cylinder, Vec3{}, 0.0, h);
    }
  }
  if (!walls_.periodic_axial) {
    const double half = 0.5 * walls_.length_m;
    const double d_top = ri - (half - xi.y);
    wall(d_top > 0.0, 2, table_.end_wall, Vec3{0.0, -1.0, 0.0}, d_top, plate_history_[2 * i]);
    const double d_bottom = ri - (xi.y + half);
    wall(d_bottom > 0.0, 4, table_.end_wall, Vec3{0.0, 1.0, 0.0}, d_bottom,
         plate_history_[2 * i + 1]);
  }
}

double DemSystem::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    e += 0.5 * p_.m[i] * norm2(p_.v[i]) + 0.5 / p_.inv_i[i] * norm2(p_.w[i]);
  }
  return e;
}

double DemSystem::translational_kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) e += 0.5 * p_.m[i] * norm2(p_.v[i]);
  return e;
}

double DemSystem::elastic_energy() const {
  double e = 0.0;
  auto spring_energy = [&](const PairParams& p, double r_eff, double delta,
                           const ContactHistory& h) {
    const double s = std::sqrt(r_eff * delta);
    const double kt0 = 8.0 * p.g_star * s;
    return hertz_energy(p.e_star, s, delta) + 0.5 * (2.0 / 3.0) * kt0 * norm2(h.xi) +
           0.5 * kt0 * norm2(h.xi_r);
  };
  const auto& hist = list_.history();
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (std::uint32_t k = list_.begin(i); k < list_.begin(i + 1); ++k) {
      const std::uint32_t j = list_.partner(k);
      const double rs = p_.r[i] + p_.r[j];
      const double dist = norm(pair_offset(p_.x[i], p_.x[j]));
      if (dist < rs)
        e += spring_energy(table_.particle, p_.r[i] * p_.r[j] / rs, rs - dist, hist[k]);
    }
    const Vec3 xi = p_.x[i];
    const double ri = p_.r[i];
    if (walls_.cylinder) {
      const double delta = ri - (walls_.radius_m - std::sqrt(xi.x * xi.x + xi.z * xi.z));
      if (delta > 0.0) e += spring_energy(table_.cylinder, ri, delta, cylinder_history_[i]);
    }
    if (!walls_.periodic_axial) {
      const double half = 0.5 * walls_.length_m;
      const double d_top = ri - (half - xi.y);
      const double d_bottom = ri - (xi.y + half);
      if (d_top > 0.0) e += spring_energy(table_.end_wall, ri, d_top, plate_history_[2 * i]);
      if (d_bottom > 0.0)
        e += spring_energy(table_.end_wall, ri, d_bottom, plate_history_[2 * i + 1]);
    }
  }
  return e;
}

Vec3 DemSystem::centre_of_mass() const {
  Vec3 s{};
  double mass = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    s += p_.m[i] * p_.x[i];
    mass += p_.m[i];
  }
  return mass > 0.0 ? (1.0 / mass) * s : s;
}

Vec3 DemSystem::momentum() const {
  Vec3 s{};
  for (std::size_t i = 0; i < p_.size(); ++i) s += p_.m[i] * p_.v[i];
  return s;
}

bool DemSystem::healthy() const {
  const double lim_r = walls_.radius_m * 1.05;
  const double lim_y = 0.5 * walls_.length_m * 1.05 + 0.01;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const Vec3 x = p_.x[i], v = p_.v[i];
    if (!std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z)) return false;
    if (walls_.cylinder && x.x * x.x + x.z * x.z > lim_r * lim_r) return false;
    if (!walls_.periodic_axial && std::fabs(x.y) > lim_y) return false;
  }
  return true;
}

std::size_t DemSystem::contact_count() const {
  std::size_t c = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (std::uint32_t k = list_.begin(i); k < list_.begin(i + 1); ++k) {
      const std::uint32_t j = list_.partner(k);
      const double rs = p_.r[i] + p_.r[j];
      if (norm2(pair_offset(p_.x[i], p_.x[j])) < rs * rs) ++c;
    }
  }
  return c;
}

}  // namespace repose::engine
