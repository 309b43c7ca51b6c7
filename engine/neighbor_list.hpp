// NeighborList: half Verlet list (each pair once, i < j) of spheres closer than r_i + r_j + skin,
// built from a cell list in which each sphere looks only for partners no larger than itself,
// within 2 r_i + skin, so that under size ratios such as the paper's 1:4 the many small spheres
// search a small neighbourhood. Contact history lives per list slot and is
// carried over on rebuild by merging the old and new sorted lists. Periodic in y on request.
// Builds use OpenMP with a result independent of the thread count. Not thread-safe to share.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/contact/params.hpp"
#include "engine/dem_state.hpp"
#include "engine/vec3.hpp"

namespace repose::engine {

struct CellGridBox {
  Vec3 lo;                  // lower corner [m]
  Vec3 hi;                  // upper corner [m]
  bool periodic_y = false;  // y wraps with period hi.y - lo.y
};

class NeighborList {
 public:
  // Rebuilds the list for positions x and radii r (positions outside the box are clamped to its
  // edge cells; with periodic_y they must already be wrapped into [lo.y, hi.y)). `block` > 0:
  // a pair whose members lie in the same block of `block` consecutive indices (the blocks of
  // the force pass) gets no transposed entry, since that pass adds its second member's share
  // itself; 0: every pair gets one.
  void build(const std::vector<Vec3>& x, const std::vector<double>& r, const CellGridBox& box,
             double skin, int threads, std::size_t block = 0);

  // Renames the particles (old index a becomes new_of_old[a]) in the stored pairs with a spring
  // (the others are dropped) and their histories, so that the next build() carries the histories
  // over to the new numbering. A pair whose members swap roles negates its tangential spring (P's
  // displacement relative to I); its rolling spring stays (the normal and w_P - w_I both change
  // sign). Until build() only the pairs and histories are valid.
  void renumber(const std::vector<std::uint32_t>& new_of_old);

  // The pairs whose springs are not zero, sorted by (i, j); and the inverse: stores `springs`
  // (sorted, i < j < n) as if a build had found them, so that the next build() carries them over.
  std::vector<PairSpring> springs() const;
  void set_springs(std::size_t n, const std::vector<PairSpring>& springs);

  std::size_t pairs() const { return j_.size(); }
  // Slots of particle i as the first member: [begin(i), begin(i+1)).
  std::uint32_t begin(std::size_t i) const { return begin_[i]; }
  std::uint32_t partner(std::size_t slot) const { return j_[slot]; }
  // The slots across blocks where particle j is the second member, in increasing slot order,
  // are the entries [second_begins()[j], second_begins()[j+1]) of the transposed order, which
  // has transposed_size() entries; transposed_entries()[k] is slot k's entry, or
  // transposed_size() (an entry of no particle's) for a slot within a block. These and the
  // arrays above as raw pointers for the force loops (n + 1 begins, one entry per slot); valid
  // until the next build() or renumber().
  const std::uint32_t* begins() const { return begin_.data(); }
  const std::uint32_t* partners() const { return j_.data(); }
  const std::uint32_t* first_members() const { return first_of_slot_.data(); }  // per slot
  const std::uint32_t* second_begins() const { return second_begin_.data(); }
  const std::uint32_t* transposed_entries() const { return entry_of_slot_.data(); }
  // Per transposed entry: its second member j.
  const std::uint32_t* second_members() const { return second_of_entry_.data(); }
  std::size_t transposed_size() const { return second_begin_.empty() ? 0 : second_begin_.back(); }

  std::vector<ContactHistory>& history() { return history_; }
  const std::vector<ContactHistory>& history() const { return history_; }

 private:
  // The last steps of build(): the springs carried from the current list to the new one
  // (new_begin_, new_j_), which then replaces it; and the transposed index for `block`; each on
  // `parts` threads.
  void carry_springs(int parts);
  void index_across_blocks(std::size_t block, int parts);

  std::vector<std::uint32_t> begin_;         // n + 1
  std::vector<std::uint32_t> j_;             // second member per slot
  std::vector<ContactHistory> history_;      // per slot
  std::vector<std::uint32_t> second_begin_;  // n + 1
  std::vector<std::uint32_t> entry_of_slot_;
  std::vector<std::uint32_t> first_of_slot_;
  std::vector<std::uint32_t> second_of_entry_;
  // Cell list scratch, kept to avoid reallocating at every rebuild.
  std::vector<std::uint32_t> cell_of_, cell_start_, cell_items_;
  std::vector<double> cell_x_, cell_y_, cell_z_, cell_r_;  // per cell item: position, radius
  std::vector<std::uint32_t> new_begin_, new_j_;
  std::vector<std::vector<std::uint32_t>> part_cells_;  // per thread: its particles per cell
  std::vector<std::vector<std::uint64_t>> part_pairs_;  // per thread: pairs found by one build
  std::vector<std::vector<std::uint32_t>> part_count_;  // per thread: its entries per i, per j
  std::vector<ContactHistory> new_history_;
};

}  // namespace repose::engine
