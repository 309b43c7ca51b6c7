// The dispatcher with the local executor: every queued job runs once and lands with its result,
// cancel (also one that comes while the job is being submitted) and stop reach a running job, a
// failing run is failed with its reason, and outcomes the store refuses (full disk) are retried
// or, on stop, requeued. Also run under ThreadSanitizer.
#include "server/executor/dispatcher.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "server/executor/local_executor.hpp"
#include "tests/server/store_fixture.hpp"

namespace repose::server {
namespace {

using namespace std::chrono_literals;

class DispatcherTest : public StoreFixture {
 protected:
  // A real short run: `steps` steps of 10 ms, progress each step, stops when cancelled.
  static JobRunner stepping_runner(int steps) {
    return [steps](const storage::JobRecord& job, const std::atomic<bool>& cancel,
                   const std::function<void(const RunReport&)>& report) {
      JobOutcome out;
      for (int i = 0; i < steps; ++i) {
        if (cancel.load()) {
          out.kind = JobOutcome::Kind::kCancelled;
          return out;
        }
        std::this_thread::sleep_for(10ms);
        out.series.t_s.push_back(0.1 * i);
        out.series.aor_deg.push_back(30.0 + job.id);
        RunReport r;
        r.progress = {"rotate", (i + 1.0) / steps, (steps - i - 1) * 0.01, 30.0, false};
        report(r);
      }
      out.kind = JobOutcome::Kind::kDone;
      out.result = test_result(job);
      return out;
    };
  }

  // A short stepping run whose end fills the store (SQLITE_FULL, as on a full disk) with a series
  // of more pages than the full file can take.
  JobRunner filling_runner() {
    return [this, inner = stepping_runner(3)](const storage::JobRecord& job,
                                              const std::atomic<bool>& cancel,
                                              const std::function<void(const RunReport&)>& report) {
      JobOutcome out = inner(job, cancel, report);
      out.series.t_s.assign(20000, 1.0);
      out.series.aor_deg.assign(20000, 31.0);
      store_->set_size_limit(1);
      return out;
    };
  }

  // The dispatcher over a local executor of `workers` threads running `runner`.
  Dispatcher local(JobRunner runner, int workers,
                   std::function<void(const storage::ResultRecord&)> on_result = nullptr) {
    return Dispatcher(store_->jobs(), store_->snapshots(),
                      std::make_unique<LocalExecutor>(std::move(runner), workers),
                      std::move(on_result), nullptr);
  }
};

TEST_F(DispatcherTest, RunsEveryQueuedJobOnceAndStoresItsResult) {
  std::vector<std::int64_t> ids;
  for (int i = 0; i < 6; ++i) ids.push_back(queue(std::string("h") + std::to_string(i)));
  std::atomic<int> results{0};
  Dispatcher pool = local(stepping_runner(3), 2, [&](const storage::ResultRecord&) { ++results; });
  pool.start();
  pool.notify();
  ASSERT_TRUE(wait_for([&] { return results.load() == 6; }));
  pool.stop();
  for (auto id : ids) {
    auto job = store_->jobs().get(id);
    EXPECT_EQ(job->status, storage::JobStatus::kDone);
    auto r = store_->results().for_job(id);
    ASSERT_TRUE(r);
    EXPECT_DOUBLE_EQ(r->aor_mean_deg, 30.0 + static_cast<double>(id));
    EXPECT_EQ(store_->jobs().series(id).t_s.size(), 3u);
  }
  EXPECT_EQ(store_->results().count(""), 6);
}

TEST_F(DispatcherTest, CancelStopsARunningJobWithinOneSecond) {
  const auto id = queue("long");
  Dispatcher pool = local(stepping_runner(100000), 1);
  pool.start();
  ASSERT_TRUE(
      wait_for([&] { return store_->jobs().get(id)->status == storage::JobStatus::kRunning; }));
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(store_->jobs().request_cancel(id), storage::JobQueue::CancelOutcome::kRequested);
  pool.cancel(id);
  ASSERT_TRUE(
      wait_for([&] { return store_->jobs().get(id)->status == storage::JobStatus::kCancelled; }));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 1s);
  pool.stop();
}

// Holds every submit() until release(): the window between a claim and its submit, held open.
class HeldSubmitExecutor final : public Executor {
 public:
  explicit HeldSubmitExecutor(std::unique_ptr<Executor> inner) : inner_(std::move(inner)) {}
  int capacity() const override { return inner_->capacity(); }
  void submit(const storage::JobRecord& job, JobCallbacks callbacks) override {
    {
      std::unique_lock lock(mutex_);
      released_changed_.wait(lock, [&] { return released_; });
    }
    inner_->submit(job, std::move(callbacks));
  }
  void cancel(std::int64_t id) override { inner_->cancel(id); }
  ExecutorStatus status() const override { return {"test", {}, 0, 0, 0}; }
  void stop() override { inner_->stop(); }
  void release() {
    {
      std::lock_guard lock(mutex_);
      released_ = true;
    }
    released_changed_.notify_all();
  }

 private:
  const std::unique_ptr<Executor> inner_;
  std::mutex mutex_;
  std::condition_variable released_changed_;
  bool released_ = false;
};

// A cancel that comes while the claimed job is still being submitted (the executor does not know
// it yet) is not lost: the dispatcher forwards the queue's request once submit() returns.
TEST_F(DispatcherTest, ACancelWhileTheJobIsBeingSubmittedIsNotLost) {
  const auto id = queue("long");
  auto held = std::make_unique<HeldSubmitExecutor>(
      std::make_unique<LocalExecutor>(stepping_runner(100000), 1));
  HeldSubmitExecutor& executor = *held;
  Dispatcher pool(store_->jobs(), store_->snapshots(), std::move(held), nullptr, nullptr);
  pool.start();
  ASSERT_TRUE(
      wait_for([&] { return store_->jobs().get(id)->status == storage::JobStatus::kRunning; }));
  ASSERT_EQ(store_->jobs().request_cancel(id), storage::JobQueue::CancelOutcome::kRequested);
  pool.cancel(id);
  executor.release();
  ASSERT_TRUE(
      wait_for([&] { return store_->jobs().get(id)->status == storage::JobStatus::kCancelled; }));
  pool.stop();
}

TEST_F(DispatcherTest, StopPutsRunningJobsBackInTheQueue) {
  const auto id = queue("long");
  Dispatcher pool = local(stepping_runner(100000), 1);
  pool.start();
  ASSERT_TRUE(wait_for([&] { return store_->jobs().get(id)->progress > 0; }));
  pool.stop();
  auto job = store_->jobs().get(id);
  EXPECT_EQ(job->status, storage::JobStatus::kQueued);
  EXPECT_EQ(job->attempts, 0);
  EXPECT_EQ(store_->results().count(""), 0);
}

// The store fills up (SQLITE_FULL, as on a full disk) just as a run ends: its result is kept and
// written once space returns, and the job is never seen done without its result.
TEST_F(DispatcherTest, AResultRefusedByAFullStoreIsWrittenOnceSpaceReturns) {
  const auto id = queue("full");
  std::atomic<int> results{0};
  Dispatcher pool = local(filling_runner(), 1, [&](const storage::ResultRecord&) { ++results; });
  pool.start();
  std::this_thread::sleep_for(Dispatcher::kRecordRetry + 1s);
  EXPECT_EQ(store_->jobs().get(id)->status, storage::JobStatus::kRunning);
  EXPECT_EQ(store_->results().count(""), 0);
  store_->set_size_limit(0);
  ASSERT_TRUE(wait_for([&] { return results.load() == 1; }, Dispatcher::kRecordRetry * 2 + 1s));
  pool.stop();
  EXPECT_EQ(store_->jobs().get(id)->status, storage::JobStatus::kDone);
  EXPECT_EQ(store_->jobs().series(id).t_s.size(), 20000u);
  EXPECT_EQ(store_->results().count(""), 1);
}

// Stopping while the store is full: the job goes back to the queue rather than staying running.
TEST_F(DispatcherTest, StoppingWhileTheStoreIsFullRequeuesTheJob) {
  const auto id = queue("full-stop");
  Dispatcher pool = local(filling_runner(), 1);
  pool.start();
  std::this_thread::sleep_for(500ms);
  pool.stop();
  EXPECT_EQ(store_->jobs().get(id)->status, storage::JobStatus::kQueued);
  EXPECT_EQ(store_->results().count(""), 0);
}

TEST_F(DispatcherTest, AFailingRunIsFailedWithItsReasonAndGivesNoResult) {
  const auto id = queue("bad");
  Dispatcher pool = local(
      [](const storage::JobRecord&, const std::atomic<bool>&,
         const std::function<void(const RunReport&)>&) {
        JobOutcome out;
        out.kind = JobOutcome::Kind::kFailed;
        out.error = "unstable run: particles escaped";
        return out;
      },
      1);
  pool.start();
  ASSERT_TRUE(
      wait_for([&] { return store_->jobs().get(id)->status == storage::JobStatus::kFailed; }));
  pool.stop();
  EXPECT_EQ(store_->jobs().get(id)->error, "unstable run: particles escaped");
  EXPECT_EQ(store_->results().count(""), 0);
}

}  // namespace
}  // namespace repose::server
