// BlockSchedule: runs the blocks of two chained passes over an OpenMP team. Each thread first runs
// its own contiguous share of the blocks, front to back, the same share at every call so that its
// data stay in its core's caches; a thread done with its share then takes blocks from the back of
// the share with most left, so that no thread waits at the pass's end for a slower core. Every
// block runs exactly once, on some thread: callers whose blocks depend on nothing but their
// index get the same results for any thread count. run_chained() is called from outside a
// parallel region, one call at a time.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>

#include <omp.h>

namespace repose::engine {

class BlockSchedule {
 public:
  explicit BlockSchedule(int threads)
      : threads_(threads < 1 ? 1 : threads),
        left_(new Left[static_cast<std::size_t>(threads_)]),
        second_(new Left[static_cast<std::size_t>(threads_)]) {}

  // Two passes in one parallel region, without a barrier between them. body1(block) runs for
  // every block of [0, blocks1); thread t of nt owns the blocks [begin1(t, nt), begin1(t + 1,
  // nt)) (begin1(0, nt) = 0, begin1(nt, nt) = blocks1, non-decreasing in t). Then body2(block)
  // runs for every block of the second pass, shared out by begin2 alike, where block b2 starts
  // only once every first-pass block in [needs(b2).first, needs(b2).second] has finished (with
  // its writes visible). Thread 0 runs its second share front to back and the others back to
  // front, since a share's front is the part that can need the blocks a thread before it
  // finished last. (An empty second pass: begin2 always 0.)
  template <class Begin1, class Body1, class Begin2, class Needs, class Body2>
  void run_chained(std::size_t blocks1, Begin1 begin1, Body1 body1, Begin2 begin2, Needs needs,
                   Body2 body2) {
    if (blocks1 > done_size_) {
      done_.reset(new std::atomic<std::uint64_t>[blocks1]);
      for (std::size_t b = 0; b < blocks1; ++b) done_[b].store(0, std::memory_order_relaxed);
      done_size_ = blocks1;
    }
    const std::uint64_t pass = ++passes_;
    std::atomic<std::uint64_t>* const done = done_.get();
#pragma omp parallel num_threads(threads_)
    {
      const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
      const std::size_t tid = static_cast<std::size_t>(omp_get_thread_num());
      left_[tid].range.store(pack(begin1(tid, nt), begin1(tid + 1, nt)));
      second_[tid].range.store(pack(begin2(tid, nt), begin2(tid + 1, nt)));
#pragma omp barrier
      run_share(left_.get(), tid, nt, all_front, [&](std::size_t b) {
        body1(b);
        done[b].store(pass, std::memory_order_release);
      });
      auto thread0_front = [](std::size_t u) { return u == 0; };
      run_share(second_.get(), tid, nt, thread0_front, [&](std::size_t b) {
        const std::pair<std::size_t, std::size_t> need = needs(b);
        for (std::size_t u = need.first; u <= need.second; ++u)
          while (done[u].load(std::memory_order_acquire) != pass) pause();
        body2(b);
      });
    }
  }

 private:
  // A share's blocks not yet taken, [next, end), in one word so that the owner (taking from one
  // end) and a thief (from the other) never both take the last one.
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
  // Runs the thread's own share of `left` (from its front if `own_front(tid)`, else from its
  // back), then, while any share has blocks left, one from the other end of the share with
  // most left.
  template <class OwnFront, class Body>
  static void run_share(Left* left, std::size_t tid, std::size_t nt, OwnFront own_front,
                        Body body) {
    std::size_t b;
    if (own_front(tid)) {
      while (take_front(left[tid], &b)) body(b);
    } else {
      while (take_back(left[tid], &b)) body(b);
    }
    for (;;) {
      std::size_t victim = nt, most = 0;
      for (std::size_t u = 0; u < nt; ++u) {
        const std::uint64_t r = left[u].range.load(std::memory_order_relaxed);
        if (end_of(r) - next_of(r) > most) most = end_of(r) - next_of(r), victim = u;
      }
      if (victim == nt) break;
      if (own_front(victim) ? take_back(left[victim], &b) : take_front(left[victim], &b)) body(b);
    }
  }
  static bool all_front(std::size_t) {
    return true;
  }
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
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
  std::unique_ptr<Left[]> left_;                        // per thread: its share of the first pass
  std::unique_ptr<Left[]> second_;                      // per thread: its share of the second pass
  std::unique_ptr<std::atomic<std::uint64_t>[]> done_;  // per first-pass block: its last pass
  std::size_t done_size_ = 0;
  std::uint64_t passes_ = 0;
};

}  // namespace repose::engine
