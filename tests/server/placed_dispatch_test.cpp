// The dispatcher with an executor whose jobs run outside the daemon (as Slurm's do): where a job
// was placed is stored, a lost run is run again up to kMaxAttempts and then failed with the
// executor's reason, and on stop a detached job stays running so that the next dispatcher
// re-attaches to it instead of running it twice. Also run under ThreadSanitizer.
#include <gtest/gtest.h>

#include <map>
#include <mutex>
#include <vector>

#include "server/executor/dispatcher.hpp"
#include "tests/server/store_fixture.hpp"

namespace repose::server {
namespace {

// RemoteTestExecutor: a test double. submit() places the job as "test:<id>" and either loses it
// at once (lose = true) or holds it until the test finishes it; stop() detaches what it holds;
// attach() takes a job placed by an earlier instance. mutex_ guards every member.
class RemoteTestExecutor final : public Executor {
 public:
  explicit RemoteTestExecutor(bool lose) : lose_(lose) {}
  int capacity() const override { return 4; }
  void submit(const storage::JobRecord& job, JobCallbacks callbacks) override {
    {
      std::lock_guard lock(mutex_);
      ++submitted_[job.id];
    }
    callbacks.placed("test:" + std::to_string(job.id));
    if (lose_) {
      callbacks.finished({JobOutcome::Kind::kLost, {}, {}, "node lost", {}});
      return;
    }
    std::lock_guard lock(mutex_);
    held_[job.id] = {job, std::move(callbacks)};
  }
  bool attach(const storage::JobRecord& job, JobCallbacks callbacks) override {
    std::lock_guard lock(mutex_);
    attached_.push_back(job.executor_ref);
    held_[job.id] = {job, std::move(callbacks)};
    return true;
  }
  void cancel(std::int64_t) override {}
  void stop() override {
    std::map<std::int64_t, Held> held;
    {
      std::lock_guard lock(mutex_);
      held.swap(held_);
    }
    for (auto& [id, h] : held)
      h.callbacks.finished({JobOutcome::Kind::kDetached, {}, {}, "goes on", {}});
  }
  ExecutorStatus status() const override { return {"test", {}, 0, 0, 0}; }

  // Ends a held job done; false when it is not held.
  bool finish_done(std::int64_t id) {
    Held h;
    {
      std::lock_guard lock(mutex_);
      auto it = held_.find(id);
      if (it == held_.end()) return false;
      h = std::move(it->second);
      held_.erase(it);
    }
    JobOutcome out;
    out.kind = JobOutcome::Kind::kDone;
    out.result = test_result(h.job);
    h.callbacks.finished(std::move(out));
    return true;
  }
  bool holds(std::int64_t id) {
    std::lock_guard lock(mutex_);
    return held_.count(id) > 0;
  }
  int submitted(std::int64_t id) {
    std::lock_guard lock(mutex_);
    return submitted_[id];
  }
  std::vector<std::string> attached() {
    std::lock_guard lock(mutex_);
    return attached_;
  }

 private:
  struct Held {
    storage::JobRecord job;
    JobCallbacks callbacks;
  };
  const bool lose_;
  std::mutex mutex_;
  std::map<std::int64_t, Held> held_;
  std::map<std::int64_t, int> submitted_;
  std::vector<std::string> attached_;
};

class PlacedDispatchTest : public StoreFixture {};

TEST_F(PlacedDispatchTest, ALostRunIsRunAgainUpToTheLimitThenFailedWithTheReason) {
  auto executor = std::make_unique<RemoteTestExecutor>(/*lose=*/true);
  RemoteTestExecutor* remote = executor.get();
  const auto id = queue("a");
  Dispatcher dispatcher(store_->jobs(), store_->snapshots(), std::move(executor), nullptr, nullptr);
  dispatcher.start();
  ASSERT_TRUE(
      wait_for([&] { return store_->jobs().get(id)->status == storage::JobStatus::kFailed; }));
  dispatcher.stop();
  const auto job = store_->jobs().get(id);
  EXPECT_EQ(remote->submitted(id), Dispatcher::kMaxAttempts);
  EXPECT_EQ(job->attempts, Dispatcher::kMaxAttempts);
  EXPECT_EQ(job->error, "node lost (3 attempts)");
}

TEST_F(PlacedDispatchTest, ADetachedJobStaysRunningAndTheNextStartReattaches) {
  const auto id = queue("a");
  {
    auto executor = std::make_unique<RemoteTestExecutor>(false);
    RemoteTestExecutor* remote = executor.get();
    Dispatcher dispatcher(store_->jobs(), store_->snapshots(), std::move(executor), nullptr,
                          nullptr);
    dispatcher.start();
    ASSERT_TRUE(wait_for([&] { return remote->holds(id); }));
    dispatcher.stop();  // detaches: the job goes on "remotely"
  }
  auto job = store_->jobs().get(id);
  EXPECT_EQ(job->status, storage::JobStatus::kRunning);
  EXPECT_EQ(job->executor_ref, "test:" + std::to_string(id));
  // A restart: recovery leaves placed jobs alone, the new dispatcher re-attaches.
  EXPECT_EQ(store_->jobs().recover_interrupted(Dispatcher::kMaxAttempts, true).kept, 1);
  auto executor = std::make_unique<RemoteTestExecutor>(false);
  RemoteTestExecutor* remote = executor.get();
  Dispatcher dispatcher(store_->jobs(), store_->snapshots(), std::move(executor), nullptr, nullptr);
  dispatcher.start();
  ASSERT_EQ(remote->attached(), std::vector<std::string>{"test:" + std::to_string(id)});
  ASSERT_TRUE(remote->finish_done(id));
  ASSERT_TRUE(
      wait_for([&] { return store_->jobs().get(id)->status == storage::JobStatus::kDone; }));
  dispatcher.stop();
  EXPECT_EQ(remote->submitted(id), 0);  // never submitted again
  EXPECT_EQ(store_->jobs().get(id)->attempts, 0);
}

}  // namespace
}  // namespace repose::server
