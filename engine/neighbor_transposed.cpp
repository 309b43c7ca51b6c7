// NeighborList's transposed index (neighbor_list.hpp): for each particle, the slots across force
// blocks where it is the second member, built after the list's search and carry.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/neighbor_list.hpp"
#include "engine/ordered_places.hpp"

namespace repose::engine {

void NeighborList::index_across_blocks(std::size_t block, int parts) {
  const std::size_t n = begin_.size() - 1;
  // For each j, the slots across blocks where it is the second member, in slot order. Each
  // thread counts, then places, the slots of a contiguous range of first members; j's entries
  // from one thread follow those from the threads before it, so the order is the slots' for any
  // thread count. j > i, so a pair lies across blocks when j is at or past the end of i's block
  // (found again only when i reaches it, without a division per particle).
  auto block_end = [block, n](std::size_t i) {
    return block == 0 ? i + 1 : std::min(n, (i / block + 1) * block);
  };
  second_begin_.resize(n + 1);
  entry_of_slot_.resize(j_.size());
  first_of_slot_.resize(j_.size());
  part_count_.resize(static_cast<std::size_t>(parts));
#pragma omp parallel num_threads(parts)
  {
    const ThreadRange own = thread_range(n);
    std::vector<std::uint32_t>& next = part_count_[own.thread];  // counts, then entries, per j
    next.assign(n, 0);
    std::size_t end = block_end(own.begin);
    for (std::size_t i = own.begin; i < own.end; ++i) {
      if (i >= end) end = block_end(i);
      for (std::uint32_t k = begin_[i]; k < begin_[i + 1]; ++k)
        if (j_[k] >= end) ++next[j_[k]];
    }
#pragma omp barrier
#pragma omp single
    {
      places_from_counts(part_count_, own.threads, n, second_begin_.data());
      second_of_entry_.resize(second_begin_[n]);
    }
    const std::uint32_t none = second_begin_[n];
    end = block_end(own.begin);
    for (std::size_t i = own.begin; i < own.end; ++i) {
      if (i >= end) end = block_end(i);
      for (std::uint32_t k = begin_[i]; k < begin_[i + 1]; ++k) {
        const std::uint32_t j = j_[k];
        first_of_slot_[k] = static_cast<std::uint32_t>(i);
        entry_of_slot_[k] = none;
        if (j >= end) {
          entry_of_slot_[k] = next[j]++;
          second_of_entry_[entry_of_slot_[k]] = j;
        }
      }
    }
  }
}

}  // namespace repose::engine
