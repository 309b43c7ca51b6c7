// The executor seam: a second Executor, built the way a batch-system one (Slurm) will be, plugs
// into the Dispatcher unchanged and gets jobs done within its capacity, cancelled, and put back
// in the queue on stop. Also run under ThreadSanitizer.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "server/executor/dispatcher.hpp"
#include "tests/server/store_fixture.hpp"

namespace repose::server {
namespace {

using namespace std::chrono_literals;

// PollingTestExecutor: a test double for the seam, not a product executor. submit() only notes
// the job as running "remotely" and returns; one poll thread it owns advances every such job by a
// step each 10 ms, reports progress, and finishes it from that thread: done after `steps` steps,
// cancelled once cancel() or stop() asked. mutex_ guards remote_, stopping_ and max_in_flight_;
// the callbacks are called with it released.
class PollingTestExecutor final : public Executor {
 public:
  PollingTestExecutor(int capacity, int steps)
      : capacity_(capacity), steps_(steps), poller_([this] { poll(); }) {}
  ~PollingTestExecutor() override { stop(); }

  int capacity() const override { return capacity_; }
  void submit(const storage::JobRecord& job, JobCallbacks callbacks) override {
    std::lock_guard lock(mutex_);
    remote_[job.id] = Remote{job, std::move(callbacks), {}, false};
    max_in_flight_ = std::max(max_in_flight_, remote_.size());
  }
  void cancel(std::int64_t id) override {
    std::lock_guard lock(mutex_);
    if (auto it = remote_.find(id); it != remote_.end()) it->second.cancel = true;
  }
  ExecutorStatus status() const override { return {"test", {}, 0, 0, 0}; }
  void stop() override {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
      for (auto& [id, r] : remote_) r.cancel = true;
    }
    if (poller_.joinable()) poller_.join();
  }

  std::size_t max_in_flight() {
    std::lock_guard lock(mutex_);
    return max_in_flight_;
  }

 private:
  struct Remote {
    storage::JobRecord job;
    JobCallbacks callbacks;
    storage::Series series;
    bool cancel = false;
  };

  // One poll: advances every remote job; returns the calls to make once the lock is released.
  std::vector<std::function<void()>> advance() {
    std::vector<std::function<void()>> calls;
    for (auto it = remote_.begin(); it != remote_.end();) {
      Remote& r = it->second;
      if (!r.cancel) {
        r.series.t_s.push_back(0.1 * static_cast<double>(r.series.t_s.size()));
        r.series.aor_deg.push_back(30.0);
      }
      const auto step = static_cast<int>(r.series.t_s.size());
      if (r.cancel || step == steps_) {
        JobOutcome outcome;
        outcome.kind = r.cancel ? JobOutcome::Kind::kCancelled : JobOutcome::Kind::kDone;
        if (!r.cancel) outcome.result = test_result(r.job);
        outcome.series = std::move(r.series);
        calls.push_back([finished = std::move(r.callbacks.finished),
                         outcome = std::move(outcome)]() mutable { finished(std::move(outcome)); });
        it = remote_.erase(it);
        continue;
      }
      RunReport report;
      report.progress = {"rotate", static_cast<double>(step) / steps_, 0.0, 30.0, false};
      report.particle_steps_per_s = 1000.0;
      calls.push_back([progress = r.callbacks.progress, report] { progress(report); });
      ++it;
    }
    return calls;
  }

  void poll() {
    std::unique_lock lock(mutex_);
    while (!stopping_ || !remote_.empty()) {
      lock.unlock();
      std::this_thread::sleep_for(10ms);
      lock.lock();
      std::vector<std::function<void()>> calls = advance();
      lock.unlock();
      for (auto& call : calls) call();
      lock.lock();
    }
  }

  const int capacity_;
  const int steps_;
  std::mutex mutex_;
  std::map<std::int64_t, Remote> remote_;
  bool stopping_ = false;
  std::size_t max_in_flight_ = 0;
  std::thread poller_;
};

class ExecutorSeamTest : public StoreFixture {};

TEST_F(ExecutorSeamTest, ASecondExecutorGetsEveryJobDoneWithinItsCapacity) {
  std::vector<std::int64_t> ids;
  for (int i = 0; i < 7; ++i) ids.push_back(queue(std::string("h") + std::to_string(i)));
  auto executor = std::make_unique<PollingTestExecutor>(3, 20);
  PollingTestExecutor& polling = *executor;
  std::atomic<int> results{0};
  std::atomic<double> throughput{0.0};
  Dispatcher dispatcher(
      store_->jobs(), store_->snapshots(), std::move(executor),
      [&](const storage::ResultRecord&) { ++results; }, [&](double pss) { throughput = pss; });
  dispatcher.start();
  dispatcher.notify();
  ASSERT_TRUE(wait_for([&] { return results.load() == 7; }));
  dispatcher.stop();
  EXPECT_EQ(polling.max_in_flight(), 3u);
  EXPECT_EQ(dispatcher.busy(), 0u);
  EXPECT_DOUBLE_EQ(throughput.load(), 1000.0);
  for (auto id : ids) {
    EXPECT_EQ(store_->jobs().get(id)->status, storage::JobStatus::kDone);
    auto r = store_->results().for_job(id);
    ASSERT_TRUE(r);
    EXPECT_DOUBLE_EQ(r->aor_mean_deg, 30.0 + static_cast<double>(id));
    EXPECT_EQ(store_->jobs().series(id).t_s.size(), 20u);
  }
}

TEST_F(ExecutorSeamTest, CancelReachesTheSecondExecutor) {
  const auto id = queue("long");
  Dispatcher dispatcher(store_->jobs(), store_->snapshots(),
                        std::make_unique<PollingTestExecutor>(1, 100000), nullptr, nullptr);
  dispatcher.start();
  ASSERT_TRUE(wait_for([&] { return store_->jobs().get(id)->progress > 0; }));
  ASSERT_EQ(store_->jobs().request_cancel(id), storage::JobQueue::CancelOutcome::kRequested);
  dispatcher.cancel(id);
  ASSERT_TRUE(
      wait_for([&] { return store_->jobs().get(id)->status == storage::JobStatus::kCancelled; }));
  dispatcher.stop();
  EXPECT_FALSE(store_->jobs().series(id).t_s.empty());  // the partial series is kept
  EXPECT_EQ(store_->results().count(""), 0);
}

TEST_F(ExecutorSeamTest, StopPutsWhatTheSecondExecutorRunsBackInTheQueue) {
  const std::vector<std::int64_t> ids = {queue("a"), queue("b"), queue("c")};
  Dispatcher dispatcher(store_->jobs(), store_->snapshots(),
                        std::make_unique<PollingTestExecutor>(2, 100000), nullptr, nullptr);
  dispatcher.start();
  ASSERT_TRUE(wait_for([&] {
    return store_->jobs().get(ids[0])->progress > 0 && store_->jobs().get(ids[1])->progress > 0;
  }));
  EXPECT_EQ(dispatcher.busy(), 2u);
  EXPECT_EQ(store_->jobs().get(ids[2])->status, storage::JobStatus::kQueued);  // no free slot
  dispatcher.stop();
  for (auto id : ids) {
    const auto job = store_->jobs().get(id);
    EXPECT_EQ(job->status, storage::JobStatus::kQueued);
    EXPECT_EQ(job->attempts, 0);
  }
  EXPECT_EQ(dispatcher.busy(), 0u);
  EXPECT_EQ(store_->results().count(""), 0);
}

}  // namespace
}  // namespace repose::server
