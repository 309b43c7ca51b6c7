// Ordered placement for the parallel counting sorts of NeighborList's build: each thread of a
// team takes a contiguous range of the items (thread_range), counts them per bucket, and the
// counts become each thread's first place per bucket, buckets in order and, within a bucket,
// threads in order (places_from_counts), so that items placed by every thread land in the same
// order for any thread count. Pure.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <omp.h>

namespace repose::engine {

// The calling thread's share [begin, end) of n items, inside an OpenMP parallel region.
struct ThreadRange {
  std::size_t thread, threads, begin, end;
};
inline ThreadRange thread_range(std::size_t n) {
  const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
  const std::size_t tid = static_cast<std::size_t>(omp_get_thread_num());
  return {tid, nt, n * tid / nt, n * (tid + 1) / nt};
}

// Call from one thread once all counts are in.

// counts[u][b]: items of thread u in bucket b, replaced by that thread's first place in b;
// start[b]: bucket b's first place (start[buckets]: the total), for b in [0, buckets].
inline void places_from_counts(std::vector<std::vector<std::uint32_t>>& counts, std::size_t threads,
                               std::size_t buckets, std::uint32_t* start) {
  std::uint32_t at = 0;
  for (std::size_t b = 0; b < buckets; ++b) {
    start[b] = at;
    for (std::size_t u = 0; u < threads; ++u) {
      const std::uint32_t count = counts[u][b];
      counts[u][b] = at;
      at += count;
    }
  }
  start[buckets] = at;
}

}  // namespace repose::engine
