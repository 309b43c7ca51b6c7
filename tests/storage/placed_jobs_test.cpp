// Jobs placed outside the daemon (a Slurm job id in executor_ref): the store keeps where each
// runs, leaves them running across a restart when asked, runs a lost one again up to the
// attempts limit, keeps the series of a running job readable, and takes a held job's phase.
#include <gtest/gtest.h>

#include <filesystem>

#include "storage/store.hpp"

namespace repose::storage {
namespace {

class PlacedJobsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("repose_placed_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    store_ = std::make_unique<Store>((dir_ / "test.db").string());
  }
  void TearDown() override {
    store_.reset();
    std::filesystem::remove_all(dir_);
  }
  std::int64_t running_job(const std::string& hash) {
    const std::string doc = R"({"preset":"tiny"})";
    const std::int64_t id = store_->jobs().insert({doc, doc, hash, "tiny"}, false).job.id;
    EXPECT_EQ(store_->jobs().claim_next()->id, id);
    return id;
  }

  std::filesystem::path dir_;
  std::unique_ptr<Store> store_;
};

TEST_F(PlacedJobsTest, RecoveryKeepsPlacedJobsRunningAndRequeuesTheRest) {
  JobQueue& jobs = store_->jobs();
  const auto placed = running_job("a");
  const auto local = running_job("b");
  jobs.set_executor_ref(placed, "slurm:41");
  const auto rec = jobs.recover_interrupted(3, /*keep_placed=*/true);
  EXPECT_EQ(rec.requeued, 1);
  EXPECT_EQ(rec.kept, 1);
  EXPECT_EQ(jobs.get(placed)->status, JobStatus::kRunning);
  EXPECT_EQ(jobs.get(placed)->executor_ref, "slurm:41");
  EXPECT_EQ(jobs.get(placed)->attempts, 0);
  EXPECT_EQ(jobs.get(local)->status, JobStatus::kQueued);
  ASSERT_EQ(jobs.running_placed().size(), 1u);
  EXPECT_EQ(jobs.running_placed()[0].id, placed);
  // Without keep_placed (the local executor), a placed job is run again here.
  const auto again = jobs.recover_interrupted(3, false);
  EXPECT_EQ(again.requeued, 1);
  EXPECT_EQ(jobs.get(placed)->status, JobStatus::kQueued);
  EXPECT_EQ(jobs.get(placed)->executor_ref, "");  // cleared with the move to queued
}

TEST_F(PlacedJobsTest, APhaseIsSetOnARunningJobOnly) {
  JobQueue& jobs = store_->jobs();
  const auto held = running_job("a");
  EXPECT_EQ(jobs.get(held)->phase, "fill");  // as the claim leaves it
  jobs.set_phase(held, "pending");           // its executor holds it (Slurm PENDING)
  EXPECT_EQ(jobs.get(held)->phase, "pending");
  EXPECT_EQ(jobs.get(held)->status, JobStatus::kRunning);
  jobs.set_phase(held, "fill");
  EXPECT_EQ(jobs.get(held)->phase, "fill");
  // A job no longer running keeps what its end wrote.
  jobs.fail(held, "lost", {});
  jobs.set_phase(held, "pending");
  EXPECT_TRUE(jobs.get(held)->phase.empty());
  EXPECT_EQ(jobs.get(held)->status, JobStatus::kFailed);
}

TEST_F(PlacedJobsTest, ALostRunIsRetriedThenFailedWithTheReason) {
  JobQueue& jobs = store_->jobs();
  const auto id = running_job("a");
  jobs.set_executor_ref(id, "slurm:7");
  EXPECT_TRUE(jobs.retry_or_fail(id, "Slurm job 7 ended NODE_FAIL", 3, {}));
  auto j = jobs.get(id);
  EXPECT_EQ(j->status, JobStatus::kQueued);
  EXPECT_EQ(j->attempts, 1);
  EXPECT_EQ(j->executor_ref, "");
  EXPECT_EQ(j->error, "Slurm job 7 ended NODE_FAIL");
  ASSERT_TRUE(jobs.claim_next());
  EXPECT_TRUE(jobs.retry_or_fail(id, "Slurm job 8 ended TIMEOUT", 3, {}));
  ASSERT_TRUE(jobs.claim_next());
  EXPECT_FALSE(jobs.retry_or_fail(id, "Slurm job 9 ended OUT_OF_MEMORY", 3, {{0.1}, {30.0}}));
  j = jobs.get(id);
  EXPECT_EQ(j->status, JobStatus::kFailed);
  EXPECT_EQ(j->attempts, 3);
  EXPECT_EQ(j->error, "Slurm job 9 ended OUT_OF_MEMORY (3 attempts)");
  EXPECT_EQ(jobs.series(id).aor_deg.size(), 1u);
  EXPECT_FALSE(jobs.retry_or_fail(id, "late", 3, {}));  // not running: untouched
  EXPECT_EQ(jobs.get(id)->error, "Slurm job 9 ended OUT_OF_MEMORY (3 attempts)");
}

TEST_F(PlacedJobsTest, ARetriedJobThatEndsDoneCarriesNoError) {
  JobQueue& jobs = store_->jobs();
  const auto id = running_job("a");
  ASSERT_TRUE(jobs.retry_or_fail(id, "Slurm job 3 ended CANCELLED outside Repose", 3, {}));
  ASSERT_TRUE(jobs.claim_next());
  ResultRecord r;
  r.preset = "tiny";
  r.aor_mean_deg = 30.0;
  jobs.complete(id, r, {});
  EXPECT_EQ(jobs.get(id)->status, JobStatus::kDone);
  EXPECT_EQ(jobs.get(id)->attempts, 1);
  EXPECT_EQ(jobs.get(id)->error, "");
}

TEST_F(PlacedJobsTest, ProgressWithTheSeriesSoFarMakesItReadableWhileRunning) {
  JobQueue& jobs = store_->jobs();
  const auto id = running_job("a");
  JobProgress p;
  p.phase = "rotate";
  p.fraction = 0.5;
  const Series so_far{{0.1, 0.2, 0.3}, {31.0, 32.0, 33.0}};
  jobs.update_progress(id, p, &so_far);
  EXPECT_EQ(jobs.series(id).aor_deg, so_far.aor_deg);
  const Series more{{0.1, 0.2, 0.3, 0.4}, {31.0, 32.0, 33.0, 34.0}};
  jobs.update_progress(id, p, &more);
  EXPECT_EQ(jobs.series(id).t_s, more.t_s);
  jobs.fail(id, "stop", {});
  jobs.update_progress(id, p, &so_far);  // not running any more: nothing written
  EXPECT_TRUE(jobs.series(id).t_s.empty());
}

}  // namespace
}  // namespace repose::storage
