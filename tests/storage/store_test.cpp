#include "storage/store.hpp"

#include "storage/schema.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <set>
#include <thread>

namespace repose::storage {
namespace {

class StoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("repose_store_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / "test.db").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static NewJob job(const std::string& hash, const std::string& preset = "tiny") {
    const std::string doc = "{\"preset\":\"" + preset + "\"}";
    return {doc, doc, hash, preset};
  }

  std::filesystem::path dir_;
  std::string path_;
};

TEST_F(StoreTest, CreatesSchemaInWalMode) {
  Store store(path_);
  EXPECT_EQ(store.schema_version(), static_cast<int>(migrations().size()));
  Connection raw(path_);
  Statement v(raw.handle(), "PRAGMA user_version");
  ASSERT_TRUE(v.step());
  EXPECT_EQ(v.column_int(0), store.schema_version());
  Statement q(raw.handle(), "PRAGMA journal_mode");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_text(0), "wal");
  Statement t(raw.handle(),
              "SELECT COUNT(*) FROM sqlite_master WHERE type='table' AND name IN ('jobs','series',"
              "'results','model_versions','sweeps','sweep_jobs','measurement_datasets',"
              "'model_extensions')");
  ASSERT_TRUE(t.step());
  EXPECT_EQ(t.column_int(0), 8);
}

TEST_F(StoreTest, ReopeningKeepsDataAndVersion) {
  std::int64_t id = 0;
  {
    Store store(path_);
    id = store.jobs().insert(job("h1"), false).job.id;
  }
  Store again(path_);
  EXPECT_EQ(again.schema_version(), static_cast<int>(migrations().size()));
  auto j = again.jobs().get(id);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->status, JobStatus::kQueued);
  EXPECT_EQ(j->spec_hash, "h1");
}

TEST_F(StoreTest, RefusesAFileFromANewerSchema) {
  {
    Connection raw(path_);
    raw.exec("PRAGMA user_version = 999");
  }
  EXPECT_THROW(Store store(path_), StorageError);
}

// SQLite's failures arrive typed (storage/errors.hpp), so that callers never read its codes.
TEST_F(StoreTest, FailuresAreTypedByWhatACallerCanDo) {
  Connection holder(path_), other(path_);
  holder.exec("CREATE TABLE t (x BLOB)");
  holder.exec("BEGIN IMMEDIATE");
  sqlite3_busy_timeout(other.handle(), 0);  // fail at once instead of after 5 s
  EXPECT_THROW(other.exec("BEGIN IMMEDIATE"), Busy);
  holder.exec("ROLLBACK");

  holder.exec("PRAGMA max_page_count = 4");  // a full disk, as Database::set_size_limit makes it
  Statement insert(holder.handle(), "INSERT INTO t VALUES (?1)");
  insert.bind_blob(1, std::string(1 << 16, 'x'));
  EXPECT_THROW(insert.run(), Full);

  EXPECT_THROW(holder.exec("SELECT * FROM no_such_table"), StorageError);
  try {
    holder.exec("SELECT * FROM no_such_table");
  } catch (const Busy&) {
    ADD_FAILURE() << "a missing table is no busy database";
  } catch (const Full&) {
    ADD_FAILURE() << "a missing table is no full disk";
  } catch (const StorageError&) {
  }
}

TEST_F(StoreTest, DeduplicatesByHashUnlessForced) {
  Store store(path_);
  auto a = store.jobs().insert(job("same"), false);
  auto b = store.jobs().insert(job("same"), false);
  auto c = store.jobs().insert(job("same"), true);
  EXPECT_TRUE(a.created);
  EXPECT_FALSE(b.created);
  EXPECT_EQ(a.job.id, b.job.id);
  EXPECT_TRUE(c.created);
  EXPECT_NE(c.job.id, a.job.id);
}

TEST_F(StoreTest, FailedJobIsNotReusedForSameHash) {
  Store store(path_);
  auto a = store.jobs().insert(job("x"), false);
  ASSERT_TRUE(store.jobs().claim_next());
  store.jobs().fail(a.job.id, "unstable", {});
  auto b = store.jobs().insert(job("x"), false);
  EXPECT_TRUE(b.created);
}

TEST_F(StoreTest, AJobWhoseCancelWasRequestedIsNotReusedForTheSameHash) {
  Store store(path_);
  auto a = store.jobs().insert(job("x"), false);
  ASSERT_TRUE(store.jobs().claim_next());
  ASSERT_EQ(store.jobs().request_cancel(a.job.id), JobQueue::CancelOutcome::kRequested);
  auto b = store.jobs().insert(job("x"), false);
  EXPECT_TRUE(b.created);
  EXPECT_NE(b.job.id, a.job.id);
  EXPECT_FALSE(b.job.cancel_requested);
}

TEST_F(StoreTest, WarmStartIsPartOfAJobsIdentity) {
  Store store(path_);
  NewJob warm = job("x");
  warm.warm_start = true;
  auto cold = store.jobs().insert(job("x"), false);
  auto w1 = store.jobs().insert(warm, false);
  auto w2 = store.jobs().insert(warm, false);
  auto cold_again = store.jobs().insert(job("x"), false);
  EXPECT_TRUE(w1.created);
  EXPECT_NE(w1.job.id, cold.job.id);
  EXPECT_TRUE(w1.job.warm_start);
  EXPECT_FALSE(w2.created);
  EXPECT_EQ(w2.job.id, w1.job.id);
  EXPECT_FALSE(cold_again.created);
  EXPECT_EQ(cold_again.job.id, cold.job.id);
}

TEST_F(StoreTest, ClaimsOldestFirstAndOnlyOnce) {
  Store store(path_);
  auto a = store.jobs().insert(job("a"), false).job.id;
  auto b = store.jobs().insert(job("b"), false).job.id;
  auto first = store.jobs().claim_next();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->id, a);
  EXPECT_EQ(first->status, JobStatus::kRunning);
  EXPECT_FALSE(first->started_at.empty());
  EXPECT_EQ(store.jobs().claim_next()->id, b);
  EXPECT_FALSE(store.jobs().claim_next());
}

TEST_F(StoreTest, ConcurrentClaimsNeverShareAJob) {
  Store store(path_);
  constexpr int kJobs = 40;
  for (int i = 0; i < kJobs; ++i) store.jobs().insert(job(std::to_string(i) + "-h"), false);
  std::mutex m;
  std::multiset<std::int64_t> claimed;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      while (auto j = store.jobs().claim_next()) {
        std::lock_guard lock(m);
        claimed.insert(j->id);
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(claimed.size(), static_cast<std::size_t>(kJobs));
  EXPECT_EQ(std::set<std::int64_t>(claimed.begin(), claimed.end()).size(),
            static_cast<std::size_t>(kJobs));
}

TEST_F(StoreTest, CompleteWritesResultAndSeriesTogether) {
  Store store(path_);
  auto id = store.jobs().insert(job("a"), false).job.id;
  store.jobs().claim_next();
  store.jobs().update_progress(id, {"rotate", 0.5, 3.0, 31.5, true});
  auto mid = store.jobs().get(id);
  EXPECT_DOUBLE_EQ(mid->progress, 0.5);
  EXPECT_DOUBLE_EQ(*mid->current_aor_deg, 31.5);
  EXPECT_EQ(mid->phase, "rotate");
  ResultRecord r;
  r.preset = "tiny";
  r.mu_s = 0.5;
  r.mu_r = 0.1;
  r.rpm = 20;
  r.drum_diameter_m = 0.08;
  r.aor_mean_deg = 30.25;
  r.aor_std_deg = 1.5;
  r.steady = true;
  r.engine_version = "0.1.0";
  r.contact_law = "hertz-mindlin/1";
  const std::int64_t rid = store.jobs().complete(id, r, {{0.1, 0.2, 0.3}, {29, 30, 31}});
  auto done = store.jobs().get(id);
  EXPECT_EQ(done->status, JobStatus::kDone);
  EXPECT_DOUBLE_EQ(done->progress, 1.0);
  auto s = store.jobs().series(id);
  ASSERT_EQ(s.t_s.size(), 3u);
  EXPECT_DOUBLE_EQ(s.aor_deg[2], 31);
  auto res = store.results().for_job(id);
  ASSERT_TRUE(res);
  EXPECT_EQ(res->id, rid);
  EXPECT_DOUBLE_EQ(res->aor_mean_deg, 30.25);
  EXPECT_EQ(res->contact_law, "hertz-mindlin/1");
  EXPECT_EQ(store.results().count("tiny"), 1);
  EXPECT_EQ(store.results().count("paper"), 0);
}

TEST_F(StoreTest, KeepsTheWarmStartFlagAndWhereAResultBranchedFrom) {
  Store store(path_);
  const auto cold = store.jobs().insert(job("cold"), false).job;
  NewJob w = job("warm");
  w.warm_start = true;
  const auto warm = store.jobs().insert(w, false).job;
  EXPECT_FALSE(store.jobs().get(cold.id)->warm_start);
  EXPECT_TRUE(store.jobs().get(warm.id)->warm_start);
  ResultRecord r;
  r.preset = "tiny";
  r.engine_version = "0.1.0";
  r.contact_law = "hertz-mindlin/1";
  store.jobs().claim_next();
  store.jobs().complete(cold.id, r, {});
  r.warm_start_job_id = cold.id;
  store.jobs().claim_next();
  store.jobs().complete(warm.id, r, {});
  EXPECT_FALSE(store.results().for_job(cold.id)->warm_start_job_id);
  EXPECT_EQ(store.results().for_job(warm.id)->warm_start_job_id, cold.id);
}

TEST_F(StoreTest, CancelQueuedAtOnceRunningOnRequest) {
  Store store(path_);
  auto a = store.jobs().insert(job("a"), false).job.id;
  auto b = store.jobs().insert(job("b"), false).job.id;
  store.jobs().claim_next();  // a runs
  EXPECT_EQ(store.jobs().request_cancel(b), JobQueue::CancelOutcome::kCancelled);
  EXPECT_EQ(store.jobs().get(b)->status, JobStatus::kCancelled);
  EXPECT_EQ(store.jobs().request_cancel(a), JobQueue::CancelOutcome::kRequested);
  EXPECT_TRUE(store.jobs().cancel_requested(a));
  store.jobs().mark_cancelled(a, {});
  EXPECT_EQ(store.jobs().get(a)->status, JobStatus::kCancelled);
  EXPECT_EQ(store.jobs().request_cancel(a), JobQueue::CancelOutcome::kAlreadyFinished);
  EXPECT_EQ(store.jobs().request_cancel(999), JobQueue::CancelOutcome::kNotFound);
}

TEST_F(StoreTest, RecoveryRequeuesThenFailsAfterThreeInterruptions) {
  Store store(path_);
  auto id = store.jobs().insert(job("a"), false).job.id;
  for (int attempt = 1; attempt <= 2; ++attempt) {
    ASSERT_TRUE(store.jobs().claim_next());
    auto rec = store.jobs().recover_interrupted(3);
    EXPECT_EQ(rec.requeued, 1);
    EXPECT_EQ(rec.failed, 0);
    auto j = store.jobs().get(id);
    EXPECT_EQ(j->status, JobStatus::kQueued);
    EXPECT_EQ(j->attempts, attempt);
  }
  ASSERT_TRUE(store.jobs().claim_next());
  auto rec = store.jobs().recover_interrupted(3);
  EXPECT_EQ(rec.failed, 1);
  auto j = store.jobs().get(id);
  EXPECT_EQ(j->status, JobStatus::kFailed);
  EXPECT_EQ(j->attempts, 3);
  EXPECT_NE(j->error.find("3 times"), std::string::npos);
}

TEST_F(StoreTest, GracefulRequeueDoesNotCountAnAttempt) {
  Store store(path_);
  auto id = store.jobs().insert(job("a"), false).job.id;
  store.jobs().claim_next();
  store.jobs().requeue(id);
  auto j = store.jobs().get(id);
  EXPECT_EQ(j->status, JobStatus::kQueued);
  EXPECT_EQ(j->attempts, 0);
}

TEST_F(StoreTest, ListsAndCountsByStatus) {
  Store store(path_);
  for (int i = 0; i < 5; ++i) store.jobs().insert(job(std::to_string(i) + "-h"), false);
  store.jobs().claim_next();
  auto counts = store.jobs().count_by_status();
  EXPECT_EQ(counts[JobStatus::kQueued], 4);
  EXPECT_EQ(counts[JobStatus::kRunning], 1);
  auto page = store.jobs().list(JobStatus::kQueued, 2, 0);
  ASSERT_EQ(page.size(), 2u);
  EXPECT_GT(page[0].id, page[1].id);
  EXPECT_EQ(store.jobs().list(std::nullopt, 10, 4).size(), 1u);
}

TEST_F(StoreTest, SweepLinksDeduplicatedJobs) {
  Store store(path_);
  auto existing = store.jobs().insert(job("a"), false).job.id;
  auto sweep = store.sweeps().create("grid", "{}", {job("a"), job("b"), job("c")}, false);
  ASSERT_EQ(sweep.job_ids.size(), 3u);
  EXPECT_EQ(sweep.job_ids[0], existing);
  auto again = store.sweeps().get(sweep.id);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->job_ids.size(), 3u);
  EXPECT_EQ(store.sweeps().count_jobs_by_status(sweep.id)[JobStatus::kQueued], 3);
  EXPECT_FALSE(store.sweeps().get(sweep.id + 1));
}

TEST_F(StoreTest, ModelVersionsAreKeptPerPreset) {
  Store store(path_);
  ModelVersionRecord m;
  m.preset = "tiny";
  m.form = "linear";
  m.coefficients_json = "[1,2]";
  m.covariance_json = "[[1,0],[0,1]]";
  m.stderr_json = "[1,1]";
  m.domain_json = "{}";
  m.result_ids = {3, 5, 8};
  m.model_json = "{}";
  m.n = 3;
  const auto v1 = store.model_versions().insert(m).id;
  m.preset = "paper";
  store.model_versions().insert(m);
  auto latest = store.model_versions().latest("tiny");
  ASSERT_TRUE(latest);
  EXPECT_EQ(latest->id, v1);
  EXPECT_EQ(latest->result_ids, (std::vector<std::int64_t>{3, 5, 8}));
  EXPECT_EQ(store.model_versions().list("").size(), 2u);
  EXPECT_FALSE(store.model_versions().latest("quick"));
}

TEST_F(StoreTest, DatasetNamesAreUsedOnceAndExtensionsStoreTheirModelVersion) {
  Store store(path_);
  DatasetRecord d{0, "plant", "csv", "aor_deg,rpm\n38,10\n", 1, "{}", ""};
  const auto stored = store.datasets().insert(d);
  ASSERT_TRUE(stored);
  EXPECT_FALSE(store.datasets().insert(d));  // the name is taken: nothing stored
  ASSERT_EQ(store.datasets().list().size(), 1u);
  EXPECT_TRUE(store.datasets().list()[0].body.empty());  // listings carry no bodies
  EXPECT_EQ(store.datasets().get("plant")->body, d.body);

  ModelVersionRecord m;
  m.preset = "quick";
  m.form = "eq3+linear(humidity_pct)";
  ExtensionRecord e;
  e.dataset_id = stored->id;
  e.term = "linear(humidity_pct)";
  const ExtensionRecord ext = store.datasets().insert_extension(&m, e);
  ASSERT_GT(m.id, 0);
  EXPECT_FALSE(m.fitted_at.empty());
  EXPECT_EQ(ext.model_version_id, m.id);
  EXPECT_EQ(store.model_versions().latest("quick")->form, m.form);
  EXPECT_EQ(store.datasets().list_extensions(stored->id).size(), 1u);
}

TEST_F(StoreTest, TheUnusedMeasurementsTableIsDropped) {
  Store store(path_);
  Connection c(path_);
  Statement q(c.handle(), "SELECT COUNT(*) FROM sqlite_master WHERE name = 'measurements'");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_int(0), 0);
}

}  // namespace
}  // namespace repose::storage
