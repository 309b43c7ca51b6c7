// BlockSchedule runs every block exactly once whatever the threads and their shares, and a
// thread done with its share takes blocks from another's.
#include "engine/block_schedule.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace repose::engine {
namespace {

TEST(BlockSchedule, RunsEveryBlockOnceForAnyThreadsAndShares) {
  for (int threads : {1, 2, 3, 8}) {
    for (std::size_t blocks : {0, 1, 5, 97}) {
      // Equal shares, and every block in the last thread's share.
      for (bool lopsided : {false, true}) {
        std::vector<std::atomic<int>> runs(blocks);
        BlockSchedule schedule(threads);
        schedule.run(
            [&](std::size_t part, std::size_t nt) {
              if (lopsided) return part == nt ? blocks : 0;
              return blocks * part / nt;
            },
            [&](std::size_t b) { runs[b].fetch_add(1); });
        for (std::size_t b = 0; b < blocks; ++b)
          EXPECT_EQ(runs[b].load(), 1) << threads << " threads, block " << b << " of " << blocks
                                       << (lopsided ? ", lopsided" : "");
      }
    }
  }
}

TEST(BlockSchedule, AnIdleThreadTakesBlocksFromABusyOnesShare) {
  constexpr std::size_t kBlocks = 40;
  std::vector<int> ran_on(kBlocks, -1);
  BlockSchedule schedule(2);
  // Thread 0 owns every block; each takes a millisecond, so thread 1 has time to take some.
  schedule.run([](std::size_t part, std::size_t) { return part == 0 ? 0 : kBlocks; },
               [&](std::size_t b) {
                 ran_on[b] = omp_get_thread_num();
                 std::this_thread::sleep_for(std::chrono::milliseconds(1));
               });
  int by_thief = 0;
  for (int t : ran_on) by_thief += t == 1 ? 1 : 0;
  EXPECT_GT(by_thief, 0);
  // The owner works front to back and the thief back to front: the thief's blocks are the last.
  for (std::size_t b = 1; b < kBlocks; ++b)
    EXPECT_FALSE(ran_on[b - 1] == 1 && ran_on[b] == 0) << "block " << b;
}

}  // namespace
}  // namespace repose::engine
