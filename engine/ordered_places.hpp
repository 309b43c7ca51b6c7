// Ordered placement for the parallel counting sorts of NeighborList's build: per-thread counts
// of items per bucket become each thread's first place per bucket, buckets in order and, within
// a bucket, threads in order, so that items placed by every thread land in the same order for
// any thread count. Pure; call from one thread once all counts are in.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace repose::engine {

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
