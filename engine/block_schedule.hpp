// BlockSchedule: runs the blocks of one pass over an OpenMP team. Each thread first runs its own
// contiguous share of the blocks, front to back, the same share at every call so that its data
// stay in its core's caches; a thread done with its share then takes blocks from the back of
// the share with most left, so that no thread waits at the pass's end for a slower core. Every
// block runs exactly once, on some thread: callers whose blocks depend on nothing but their
// index get the same results for any thread count. Passes may share an instance when they run
// one after another; run() is called from outside a parallel region.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

#include <omp.h>

namespace repose::engine {

class BlockSchedule {
 public:
  explicit BlockSchedule(int threads)
      : threads_(threads < 1 ? 1 : threads), left_(new Left[static_cast<std::size_t>(threads_)]) {}

  // Runs body(block) for every block of [0, share_begin(nt, nt)); thread t of nt owns the
  // blocks [share_begin(t, nt), share_begin(t + 1, nt)) (share_begin(0, nt) = 0,
  // non-decreasing in t).
  template <class ShareBegin, class Body>
  void run(ShareBegin share_begin, Body body) {
#pragma omp parallel num_threads(threads_)
    {
      const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
      const std::size_t tid = static_cast<std::size_t>(omp_get_thread_num());
      left_[tid].range.store(pack(share_begin(tid, nt), share_begin(tid + 1, nt)));
#pragma omp barrier
      std::size_t b;
      while (take_front(left_[tid], &b)) body(b);
      for (;;) {
        std::size_t victim = nt, most = 0;
        for (std::size_t u = 0; u < nt; ++u) {
          const std::uint64_t r = left_[u].range.load(std::memory_order_relaxed);
          if (end_of(r) - next_of(r) > most) most = end_of(r) - next_of(r), victim = u;
        }
        if (victim == nt) break;
        if (take_back(left_[victim], &b)) body(b);
      }
    }
  }

 private:
  // A share's blocks not yet taken, [next, end), in one word so that the owner (taking from the
  // front) and a thief (from the back) never both take the last one.
  struct alignas(64) Left {
    std::atomic<std::uint64_t> range{0};
  };
  static std::uint64_t pack(std::size_t next, std::size_t end) {
    return static_cast<std::uint64_t>(next) | static_cast<std::uint64_t>(end) << 32;
  }
  static std::uint64_t next_of(std::uint64_t r) {
    return r & 0xffffffffu;
  }
  static std::uint64_t end_of(std::uint64_t r) {
    return r >> 32;
  }
  static bool take_front(Left& l, std::size_t* b) {
    std::uint64_t r = l.range.load(std::memory_order_relaxed);
    do {
      if (next_of(r) >= end_of(r)) return false;
    } while (!l.range.compare_exchange_weak(r, r + 1, std::memory_order_relaxed));
    *b = static_cast<std::size_t>(next_of(r));
    return true;
  }
  static bool take_back(Left& l, std::size_t* b) {
    std::uint64_t r = l.range.load(std::memory_order_relaxed);
    do {
      if (next_of(r) >= end_of(r)) return false;
    } while (
        !l.range.compare_exchange_weak(r, r - (std::uint64_t{1} << 32), std::memory_order_relaxed));
    *b = static_cast<std::size_t>(end_of(r) - 1);
    return true;
  }

  int threads_;
  std::unique_ptr<Left[]> left_;
};

}  // namespace repose::engine
