// DemSystem's neighbour-list rebuild (engine/dem_system.hpp): the periodic wrap and the
// occasional spatial re-sort, the list itself, and what the force passes keep per slot, per
// particle and per block beside it.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "engine/contact/geometry.hpp"
#include "engine/dem_system.hpp"
#include "engine/spatial_sort.hpp"

namespace repose::engine {

CellGridBox DemSystem::grid_box() const {
  // The particles' bounding box (cells beyond it would stay empty); the full period in y when
  // periodic, so that cells wrap.
  CellGridBox box;
  double lx = 1e300, ly = 1e300, lz = 1e300, hx = -1e300, hy = -1e300, hz = -1e300;
  const Vec3* const x = p_.x.data();
  const std::size_t n = p_.size();
#pragma omp parallel for schedule(static) num_threads(threads_) \
    reduction(min : lx, ly, lz) reduction(max : hx, hy, hz)
  for (std::size_t i = 0; i < n; ++i) {
    lx = std::min(lx, x[i].x), ly = std::min(ly, x[i].y), lz = std::min(lz, x[i].z);
    hx = std::max(hx, x[i].x), hy = std::max(hy, x[i].y), hz = std::max(hz, x[i].z);
  }
  box.lo = {lx, ly, lz};
  box.hi = {hx, hy, hz};
  if (n == 0) box.lo = box.hi = Vec3{};
  box.hi = box.hi + Vec3{1e-9, 1e-9, 1e-9};
  box.periodic_y = walls_.periodic_axial;
  if (box.periodic_y) {
    box.lo.y = -0.5 * walls_.length_m;
    box.hi.y = 0.5 * walls_.length_m;
  }
  return box;
}

void DemSystem::sort_spatially() {
  const std::size_t n = p_.size();
  if (n == 0) return;
  const CellGridBox box = grid_box();
  double r_max = 0.0;
  for (double r : p_.r) r_max = std::max(r_max, r);
  // Cells in order of the longest axis first, so that one layer of cells across it holds as few
  // particles as possible: a particle's neighbours then lie within about a layer of it in memory.
  CellOrder order;
  order.lo = box.lo;
  order.cell = 2.0 * r_max + skin_;
  const double extent[3] = {box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z};
  order.axis = {0, 1, 2};
  std::stable_sort(order.axis.begin(), order.axis.end(),
                   [&](int a, int b) { return extent[a] > extent[b]; });
  auto cells = [&](double e) { return std::max(1.0, std::floor(e / order.cell)); };
  order.cells = {1e9, cells(extent[order.axis[1]]), cells(extent[order.axis[2]])};
  order.radix = {order.cells[1], order.cells[2]};
  const std::vector<std::uint32_t> old_of_new = cell_order(p_.x, order);
  std::vector<std::uint32_t> new_of_old(n);
  for (std::size_t k = 0; k < n; ++k) new_of_old[old_of_new[k]] = static_cast<std::uint32_t>(k);

  p_.permute(old_of_new);
  reorder(wall_history_, old_of_new);
  reorder(wall_touch_, old_of_new);
  list_.renumber(new_of_old);
}

void DemSystem::rebuild() {
  // Every per-particle and per-slot sweep here but the occasional re-sort runs on the threads:
  // a part left to one thread idles the others, and a flowing drum rebuilds every 30-odd steps.
  const std::size_t n = p_.size();
  if (walls_.periodic_axial) {
    const double len = walls_.length_m;
    Vec3* const x = p_.x.data();
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (std::size_t i = 0; i < n; ++i) x[i].y -= len * std::floor(x[i].y / len + 0.5);
  }
  if (sort_every_ > 0 && rebuilds_ % sort_every_ == 0) sort_spatially();
  pair_block_ = pair_block_size(p_.size());
  list_.build(p_.x, p_.r, grid_box(), skin_, threads_, pair_block_);
  pack_members();
  // A slot with a carried spring was touching at the last evaluation (a touching contact with
  // zero springs has nothing to clear). Second-member shares are zero except behind a contact,
  // so the gather reads them without a flag; the spare entry past them takes the writes of
  // the slots within a block.
  const ContactHistory* const hist = list_.history().data();
  const std::size_t slots = list_.pairs();
  touching_.resize(slots);
  std::uint8_t* const touching = touching_.data();
  // The pair pass finds a slot's share by its byte offset, in 32 bits.
  if ((list_.transposed_size() + 1) * sizeof(PairShare) > UINT32_MAX)
    throw std::length_error("DemSystem: too many neighbour pairs across force blocks");
  share_offset_.resize(slots);
  std::uint32_t* const share_offset = share_offset_.data();
  const std::uint32_t* const entry = list_.transposed_entries();
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::size_t k = 0; k < slots; ++k) {
    touching[k] = has_spring(hist[k]) ? 1 : 0;
    share_offset[k] = static_cast<std::uint32_t>(entry[k] * sizeof(PairShare));
  }
  second_share_.resize(list_.transposed_size() + 1);
  PairShare* const share = second_share_.data();
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::size_t q = 0; q < second_share_.size(); ++q) share[q] = PairShare{};
  find_share_sources();
  find_wall_candidates();
  ++rebuilds_;
}

void DemSystem::pack_members() {
  const std::size_t n = p_.size();
  members_.resize(n);
  x_at_build_.resize(n);
  // Only the AVX-512 walk reads the records (the portable one, x and r: without the copy, 2-3 %
  // faster there).
  reach_.resize(walk_pairs_reads_reach() ? n : 0);
  const bool reach = !reach_.empty();
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::size_t i = 0; i < n; ++i) {
    members_[i] = PairMember{p_.v[i], p_.w[i], p_.r[i], p_.m[i]};
    x_at_build_[i] = p_.x[i];
    if (reach) reach_[i] = PairReach{p_.x[i].x, p_.x[i].y, p_.x[i].z, p_.r[i]};
  }
}

void DemSystem::find_share_sources() {
  const std::size_t n = p_.size();
  const std::size_t blocks = (n + kSecondPassBlock - 1) / kSecondPassBlock;
  share_source_.resize(blocks);
  for (std::size_t b = 0; b < blocks; ++b)
    share_source_[b] = static_cast<std::uint32_t>(b * kSecondPassBlock / pair_block_);
  // A pair writes (and reads) its second member's block from its first member's pair block:
  // the lowest such block per second-pass block, found per thread and merged (a minimum, in any
  // order).
  const std::uint32_t* const begin = list_.begins();
  const std::uint32_t* const partner = list_.partners();
#pragma omp parallel num_threads(threads_)
  {
    std::vector<std::uint32_t> lowest(share_source_);
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t src = static_cast<std::uint32_t>(i / pair_block_);
      for (std::uint32_t k = begin[i]; k < begin[i + 1]; ++k) {
        std::uint32_t& low = lowest[partner[k] / kSecondPassBlock];
        low = std::min(low, src);
      }
    }
#pragma omp critical(repose_share_sources)
    for (std::size_t b = 0; b < blocks; ++b)
      share_source_[b] = std::min(share_source_[b], lowest[b]);
  }
}

void DemSystem::find_wall_candidates() {
  const std::size_t n = p_.size();
  // Within a skin of touching: rho > R - skin - r, or |y| > L/2 - skin - r.
  const double reach = walls_.radius_m - skin_;
  const double half = 0.5 * walls_.length_m - skin_;
  const std::size_t blocks = (n + kSecondPassBlock - 1) / kSecondPassBlock;
  auto candidate = [&](std::size_t i) {
    const Vec3 x = p_.x[i];
    const double r = p_.r[i];
    const bool cylinder = walls_.cylinder && may_touch_cylinder(x, r, reach);
    const bool plates = !walls_.periodic_axial && std::fabs(x.y) > half - r;
    return cylinder || plates || wall_touch_[i] != 0;
  };
  // Counted per block, summed, then listed per block: ascending for any thread count.
  wall_candidate_begin_.assign(blocks + 1, 0);
  std::uint32_t* const begin = wall_candidate_begin_.data();
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::size_t b = 0; b < blocks; ++b)
    for (std::size_t i = b * kSecondPassBlock; i < std::min(n, (b + 1) * kSecondPassBlock); ++i)
      begin[b + 1] += candidate(i) ? 1 : 0;
  for (std::size_t b = 0; b < blocks; ++b) begin[b + 1] += begin[b];
  wall_candidates_.resize(begin[blocks]);
  std::uint32_t* const out = wall_candidates_.data();
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::size_t b = 0; b < blocks; ++b) {
    std::uint32_t at = begin[b];
    for (std::size_t i = b * kSecondPassBlock; i < std::min(n, (b + 1) * kSecondPassBlock); ++i)
      if (candidate(i)) out[at++] = static_cast<std::uint32_t>(i);
  }
}

}  // namespace repose::engine
