// BlockSchedule runs every block exactly once whatever the threads and their shares, and a
// thread done with its share takes blocks from another's; chained passes start a second-pass
// block only after the first-pass blocks it needs, and no later.
#include "engine/block_schedule.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <utility>
#include <vector>

namespace repose::engine {
namespace {

// The first pass alone: a chained run whose second pass is empty.
template <class Share, class Body>
void run_one_pass(BlockSchedule& schedule, std::size_t blocks, Share share, Body body) {
  schedule.run_chained(
      blocks, share, body, [](std::size_t, std::size_t) { return std::size_t{0}; },
      [](std::size_t b) {
        return std::pair<std::size_t, std::size_t>{b, b};
      },
      [](std::size_t) {});
}

TEST(BlockSchedule, RunsEveryBlockOnceForAnyThreadsAndShares) {
  for (int threads : {1, 2, 3, 8}) {
    for (std::size_t blocks : {0, 1, 5, 97}) {
      // Equal shares, and every block in the last thread's share.
      for (bool lopsided : {false, true}) {
        std::vector<std::atomic<int>> runs(blocks);
        BlockSchedule schedule(threads);
        run_one_pass(
            schedule, blocks,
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
  run_one_pass(
      schedule, kBlocks, [](std::size_t part, std::size_t) { return part == 0 ? 0 : kBlocks; },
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

TEST(BlockSchedule, ChainedPassesRunEveryBlockOnceAfterTheBlocksItNeeds) {
  for (int threads : {1, 2, 3, 8}) {
    for (std::size_t blocks : {1, 5, 97}) {
      for (bool lopsided : {false, true}) {
        // Four second-pass blocks per first-pass block; each needs its own and the two before.
        const std::size_t blocks2 = 4 * blocks;
        std::vector<std::atomic<int>> runs1(blocks), runs2(blocks2);
        std::atomic<int> early{0};
        BlockSchedule schedule(threads);
        auto share = [lopsided](std::size_t total) {
          return [lopsided, total](std::size_t part, std::size_t nt) {
            if (lopsided) return part == nt ? total : 0;
            return total * part / nt;
          };
        };
        auto needs = [](std::size_t b2) {
          const std::size_t own = b2 / 4;
          return std::pair<std::size_t, std::size_t>{own < 2 ? 0 : own - 2, own};
        };
        for (int pass = 0; pass < 3; ++pass) {  // the same instance, pass after pass
          schedule.run_chained(
              blocks, share(blocks),
              [&](std::size_t b) {
                std::this_thread::sleep_for(std::chrono::microseconds(b % 3 == 0 ? 200 : 0));
                runs1[b].fetch_add(1);
              },
              share(blocks2), needs,
              [&](std::size_t b2) {
                const auto [lo, hi] = needs(b2);
                for (std::size_t u = lo; u <= hi; ++u)
                  if (runs1[u].load() != pass + 1) early.fetch_add(1);
                runs2[b2].fetch_add(1);
              });
          for (std::size_t b = 0; b < blocks; ++b)
            ASSERT_EQ(runs1[b].load(), pass + 1) << threads << " threads, block " << b;
          for (std::size_t b = 0; b < blocks2; ++b)
            ASSERT_EQ(runs2[b].load(), pass + 1) << threads << " threads, second block " << b;
          EXPECT_EQ(early.load(), 0) << threads << " threads, " << blocks << " blocks";
        }
      }
    }
  }
}

TEST(BlockSchedule, ASecondPassBlockStartsWhileAnotherThreadFinishesTheFirstPass) {
  constexpr std::size_t kBlocks = 20;
  std::atomic<bool> last_started{false};
  std::atomic<bool> last_done{false};
  std::atomic<int> started_before{0};
  BlockSchedule schedule(2);
  // Thread 0 owns every first-pass block; the thief takes the last, which is slow, from the
  // back. The second-pass blocks before it need only their own first-pass block. The first block
  // waits (at most 5 s) until the last has begun, so that on a loaded host, where the thief may
  // not run for a while, thread 0 cannot reach the last block itself first.
  auto all_to_thread0 = [](std::size_t part, std::size_t) { return part == 0 ? 0 : kBlocks; };
  schedule.run_chained(
      kBlocks, all_to_thread0,
      [&](std::size_t b) {
        if (b == 0) {
          for (int waited = 0; !last_started.load() && waited < 5000; ++waited)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        if (b + 1 == kBlocks) last_started.store(true);
        std::this_thread::sleep_for(std::chrono::milliseconds(b + 1 == kBlocks ? 200 : 5));
        if (b + 1 == kBlocks) last_done.store(true);
      },
      all_to_thread0,
      [](std::size_t b) {
        return std::pair<std::size_t, std::size_t>{b, b};
      },
      [&](std::size_t) {
        if (!last_done.load()) started_before.fetch_add(1);
      });
  EXPECT_GT(started_before.load(), 0);
}

}  // namespace
}  // namespace repose::engine
