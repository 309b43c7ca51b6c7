#include "server/worker_pool.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include "api/metrics.hpp"
#include "api/model_registry.hpp"
#include "model/predict.hpp"
#include "server/refit_loop.hpp"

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
    return store_->insert_job({"{}", "{}", hash, "tiny"}, false).job.id;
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
    auto job = store_->get_job(id);
    EXPECT_EQ(job->status, storage::JobStatus::kDone);
    auto r = store_->result_for_job(id);
    ASSERT_TRUE(r);
    EXPECT_DOUBLE_EQ(r->aor_mean_deg, 30.0 + static_cast<double>(id));
    EXPECT_EQ(store_->get_series(id).t_s.size(), 3u);
  }
  EXPECT_EQ(store_->count_results(""), 6);
}

TEST_F(WorkerPoolTest, CancelStopsARunningJobWithinOneSecond) {
  const auto id = queue("long");
  WorkerPool pool(*store_, stepping_runner(100000), 1, nullptr, nullptr);
  pool.start();
  ASSERT_TRUE(
      wait_for([&] { return store_->get_job(id)->status == storage::JobStatus::kRunning; }));
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(store_->request_cancel(id), storage::Store::CancelOutcome::kRequested);
  pool.cancel(id);
  ASSERT_TRUE(
      wait_for([&] { return store_->get_job(id)->status == storage::JobStatus::kCancelled; }));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 1s);
  pool.stop();
}

TEST_F(WorkerPoolTest, StopPutsRunningJobsBackInTheQueue) {
  const auto id = queue("long");
  WorkerPool pool(*store_, stepping_runner(100000), 1, nullptr, nullptr);
  pool.start();
  ASSERT_TRUE(wait_for([&] { return store_->get_job(id)->progress > 0; }));
  pool.stop();
  auto job = store_->get_job(id);
  EXPECT_EQ(job->status, storage::JobStatus::kQueued);
  EXPECT_EQ(job->attempts, 0);
  EXPECT_EQ(store_->count_results(""), 0);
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
  EXPECT_EQ(store_->get_job(id)->status, storage::JobStatus::kRunning);
  EXPECT_EQ(store_->count_results(""), 0);
  store_->set_size_limit(0);
  ASSERT_TRUE(wait_for([&] { return results.load() == 1; }, WorkerPool::kRecordRetry * 2 + 1s));
  pool.stop();
  EXPECT_EQ(store_->get_job(id)->status, storage::JobStatus::kDone);
  EXPECT_EQ(store_->get_series(id).t_s.size(), 20000u);
  EXPECT_EQ(store_->count_results(""), 1);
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
  EXPECT_EQ(store_->get_job(id)->status, storage::JobStatus::kQueued);
  EXPECT_EQ(store_->count_results(""), 0);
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
  ASSERT_TRUE(wait_for([&] { return store_->get_job(id)->status == storage::JobStatus::kFailed; }));
  pool.stop();
  EXPECT_EQ(store_->get_job(id)->error, "unstable run: particles escaped");
  EXPECT_EQ(store_->count_results(""), 0);
}

// Results of eq. 3 with a = 25 instead of 19.07 (the other coefficients as printed).
storage::ResultRecord synthetic(double mu_s, double mu_r, double rpm) {
  const double w = rpm * 2 * 3.141592653589793 / 60, d = 0.14;
  const double fr = std::sqrt(w * w * d / (2 * 9.81));
  storage::ResultRecord r;
  r.source = "import:test";
  r.preset = "quick";
  r.mu_s = mu_s;
  r.mu_r = mu_r;
  r.rpm = rpm;
  r.drum_diameter_m = d;
  r.aor_mean_deg =
      25.0 * (1 + 0.82 * fr) *
      (1 + 1.37 * mu_s * mu_s * (mu_r + 0.11) / ((mu_s * mu_s + 0.02) * (mu_r + 0.35)));
  r.aor_std_deg = 0.3;
  r.steady = true;
  r.engine_version = "test";
  r.contact_law = "test";
  return r;
}

double predicted(const api::ActiveModel& m, double mu_s, double mu_r, double rpm) {
  model::Observation q;
  q.mu_s = mu_s;
  q.mu_r = mu_r;
  q.drum_diameter_m = 0.14;
  q.froude = model::froude_from_rpm(rpm, 0.14);
  return model::predict(m.model, q).aor_deg;
}

TEST_F(WorkerPoolTest, RefitCoalescesBurstsAndKeepsPresetsApart) {
  api::ModelRegistry models;
  api::Metrics metrics;
  RefitLoop refits(*store_, models, metrics, 8);
  refits.start();
  std::vector<storage::ResultRecord> burst;
  for (double rpm : {5.0, 10.0, 20.0, 30.0})
    for (double mu_s : {0.2, 0.5, 0.8})
      for (double mu_r : {0.1, 0.35}) burst.push_back(synthetic(mu_s, mu_r, rpm));
  store_->insert_results(burst);
  for (int i = 0; i < 20; ++i) refits.schedule("quick");  // a burst of landings
  ASSERT_TRUE(wait_for([&] { return models.get("quick")->version > 0; }));
  std::this_thread::sleep_for(400ms);
  refits.stop();
  const auto versions = store_->list_model_versions("");
  ASSERT_EQ(versions.size(), 1u);  // one fit for the whole burst
  EXPECT_EQ(versions[0].preset, "quick");
  EXPECT_EQ(versions[0].n, 24);
  // The refitted model reproduces the data-generating law at a point between the data.
  EXPECT_NEAR(predicted(*models.get("quick"), 0.6, 0.25, 15), synthetic(0.6, 0.25, 15).aor_mean_deg,
              0.1);
  EXPECT_EQ(models.get("paper")->version, 0);
  EXPECT_EQ(models.get("tiny")->version, 0);
}

TEST_F(WorkerPoolTest, TooFewResultsKeepTheReferenceModel) {
  api::ModelRegistry models;
  api::Metrics metrics;
  RefitLoop refits(*store_, models, metrics, 8);
  store_->insert_results({synthetic(0.5, 0.2, 10), synthetic(0.8, 0.35, 20)});
  EXPECT_FALSE(refits.refit("quick"));
  EXPECT_EQ(models.get("quick")->version, 0);
  EXPECT_TRUE(store_->list_model_versions("").empty());
}

TEST_F(WorkerPoolTest, RefitCarriesAClosedLoopExtensionOntoTheNewFit) {
  api::ModelRegistry models;
  api::Metrics metrics;
  // An extended model: the reference form times (1 + k_h (humidity_pct - 50)), k_h = 0.002.
  auto extended = std::make_shared<api::ActiveModel>(*models.reference());
  extended->version = 5;
  extended->preset = "quick";
  model::Term humidity;
  humidity.coefficient = "k_h";
  humidity.kind = model::TermKind::kLinear;
  humidity.x = "humidity_pct";
  humidity.x0 = 50.0;
  auto& m = extended->model;
  m.form.terms.push_back(humidity);
  m.params.conservativeResize(7);
  m.params[6] = 0.002;
  m.covariance = Eigen::MatrixXd::Zero(7, 7);
  m.covariance(6, 6) = 1e-8;
  m.domain.covariates["humidity_pct"] = {30.0, 70.0};
  models.install(extended);

  RefitLoop refits(*store_, models, metrics, 8);
  std::vector<storage::ResultRecord> results;
  for (double rpm : {5.0, 10.0, 20.0, 30.0})
    for (double mu_s : {0.2, 0.5, 0.8})
      for (double mu_r : {0.1, 0.35}) results.push_back(synthetic(mu_s, mu_r, rpm));
  store_->insert_results(results);
  ASSERT_TRUE(refits.refit("quick"));

  const auto now = models.get("quick");
  EXPECT_NE(now->version, 5);  // a new stored version answers
  ASSERT_EQ(now->model.form.terms.size(), 1u);
  EXPECT_EQ(now->model.form.terms[0].x, "humidity_pct");
  EXPECT_DOUBLE_EQ(now->model.param("k_h"), 0.002);
  // The base now follows the new results: at the centre humidity the data-generating law, and
  // 10 points above it 2 % more.
  model::Observation q;
  q.mu_s = 0.6;
  q.mu_r = 0.25;
  q.drum_diameter_m = 0.14;
  q.froude = model::froude_from_rpm(15, 0.14);
  q.covariates["humidity_pct"] = 50.0;
  const double truth = synthetic(0.6, 0.25, 15).aor_mean_deg;
  EXPECT_NEAR(model::predict(now->model, q).aor_deg, truth, 0.1);
  q.covariates["humidity_pct"] = 60.0;
  EXPECT_NEAR(model::predict(now->model, q).aor_deg, truth * 1.02, 0.1);
  const auto versions = store_->list_model_versions("quick");
  ASSERT_EQ(versions.size(), 1u);
  EXPECT_EQ(versions[0].id, now->version);
  EXPECT_EQ(versions[0].n, 24);
}

TEST_F(WorkerPoolTest, StoredModelIsReinstalledOnStart) {
  {
    api::ModelRegistry models;
    api::Metrics metrics;
    RefitLoop refits(*store_, models, metrics, 4);
    std::vector<storage::ResultRecord> data;
    for (double rpm : {5.0, 30.0})
      for (double mu_s : {0.2, 0.8})
        for (double mu_r : {0.1, 0.5}) data.push_back(synthetic(mu_s, mu_r, rpm));
    store_->insert_results(data);
    ASSERT_TRUE(refits.refit("quick"));
  }
  api::ModelRegistry fresh;
  api::Metrics metrics;
  RefitLoop again(*store_, fresh, metrics, 4);
  again.start();
  again.stop();
  EXPECT_EQ(fresh.get("quick")->version, store_->latest_model_version("quick")->id);
  EXPECT_NEAR(predicted(*fresh.get("quick"), 0.6, 0.25, 15), synthetic(0.6, 0.25, 15).aor_mean_deg,
              0.2);
}

}  // namespace
}  // namespace repose::server
