#include "server/worker_pool.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>


namespace repose::server {
namespace {

using namespace std::chrono_literals;

class WorkerPoolTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("repose_pool_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    store_ = std::make_unique<storage::Store>((dir_ / "t.db").string());
  }
  void TearDown() override {
    store_.reset();
    std::filesystem::remove_all(dir_);
  }

  std::int64_t queue(const std::string& hash) {
    return store_->jobs().insert({"{}", "{}", hash, "tiny"}, false).job.id;
  }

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
      out.result.preset = job.preset;
      out.result.aor_mean_deg = 30.0 + static_cast<double>(job.id);
      out.result.engine_version = "test";
      out.result.contact_law = "test";
      return out;
    };
  }

  template <class Pred>
  bool wait_for(Pred pred, std::chrono::milliseconds timeout = 5000ms) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (pred()) return true;
      std::this_thread::sleep_for(5ms);
    }
    return pred();
  }

  std::filesystem::path dir_;
  std::unique_ptr<storage::Store> store_;
};

TEST_F(WorkerPoolTest, RunsEveryQueuedJobOnceAndStoresItsResult) {
  std::vector<std::int64_t> ids;
  for (int i = 0; i < 6; ++i) ids.push_back(queue("h" + std::to_string(i)));
  std::atomic<int> results{0};
  WorkerPool pool(
      *store_, stepping_runner(3), 2, [&](const storage::ResultRecord&) { ++results; }, nullptr);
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

TEST_F(WorkerPoolTest, CancelStopsARunningJobWithinOneSecond) {
  const auto id = queue("long");
  WorkerPool pool(*store_, stepping_runner(100000), 1, nullptr, nullptr);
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

TEST_F(WorkerPoolTest, StopPutsRunningJobsBackInTheQueue) {
  const auto id = queue("long");
  WorkerPool pool(*store_, stepping_runner(100000), 1, nullptr, nullptr);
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
TEST_F(WorkerPoolTest, AResultRefusedByAFullStoreIsWrittenOnceSpaceReturns) {
  const auto id = queue("full");
  std::atomic<int> results{0};
  const JobRunner inner = stepping_runner(3);
  WorkerPool pool(
      *store_,
      [&](const storage::JobRecord& job, const std::atomic<bool>& cancel,
          const std::function<void(const RunReport&)>& report) {
        JobOutcome out = inner(job, cancel, report);
        out.series.t_s.assign(20000, 1.0);  // more pages than the full file can take
        out.series.aor_deg.assign(20000, 31.0);
        store_->set_size_limit(1);
        return out;
      },
      1, [&](const storage::ResultRecord&) { ++results; }, nullptr);
  pool.start();
  std::this_thread::sleep_for(WorkerPool::kRecordRetry + 1s);
  EXPECT_EQ(store_->jobs().get(id)->status, storage::JobStatus::kRunning);
  EXPECT_EQ(store_->results().count(""), 0);
  store_->set_size_limit(0);
  ASSERT_TRUE(wait_for([&] { return results.load() == 1; }, WorkerPool::kRecordRetry * 2 + 1s));
  pool.stop();
  EXPECT_EQ(store_->jobs().get(id)->status, storage::JobStatus::kDone);
  EXPECT_EQ(store_->jobs().series(id).t_s.size(), 20000u);
  EXPECT_EQ(store_->results().count(""), 1);
}

// Stopping while the store is full: the job goes back to the queue rather than staying running.
TEST_F(WorkerPoolTest, StoppingWhileTheStoreIsFullRequeuesTheJob) {
  const auto id = queue("full-stop");
  const JobRunner inner = stepping_runner(3);
  WorkerPool pool(
      *store_,
      [&](const storage::JobRecord& job, const std::atomic<bool>& cancel,
          const std::function<void(const RunReport&)>& report) {
        JobOutcome out = inner(job, cancel, report);
        out.series.t_s.assign(20000, 1.0);
        out.series.aor_deg.assign(20000, 31.0);
        store_->set_size_limit(1);
        return out;
      },
      1, nullptr, nullptr);
  pool.start();
  std::this_thread::sleep_for(500ms);
  pool.stop();
  EXPECT_EQ(store_->jobs().get(id)->status, storage::JobStatus::kQueued);
  EXPECT_EQ(store_->results().count(""), 0);
}

TEST_F(WorkerPoolTest, AFailingRunIsFailedWithItsReasonAndGivesNoResult) {
  const auto id = queue("bad");
  WorkerPool pool(
      *store_,
      [](const storage::JobRecord&, const std::atomic<bool>&,
         const std::function<void(const RunReport&)>&) {
        JobOutcome out;
        out.kind = JobOutcome::Kind::kFailed;
        out.error = "unstable run: particles escaped";
        return out;
      },
      1, nullptr, nullptr);
  pool.start();
  ASSERT_TRUE(wait_for([&] { return store_->jobs().get(id)->status == storage::JobStatus::kFailed; }));
  pool.stop();
  EXPECT_EQ(store_->jobs().get(id)->error, "unstable run: particles escaped");
  EXPECT_EQ(store_->results().count(""), 0);
}

}  // namespace
}  // namespace repose::server
