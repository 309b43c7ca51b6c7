#include "service/refit/refit_loop.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "model/predict.hpp"
#include "service/model_registry.hpp"
#include "tests/server/store_fixture.hpp"

namespace repose::service {
namespace {

using namespace std::chrono_literals;

// A temporary store (store_) and wait_for, as the dispatcher tests use.
class RefitLoopTest : public server::StoreFixture {};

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

double predicted(const ActiveModel& m, double mu_s, double mu_r, double rpm) {
  model::Observation q;
  q.mu_s = mu_s;
  q.mu_r = mu_r;
  q.drum_diameter_m = 0.14;
  q.froude = model::froude_from_rpm(rpm, 0.14);
  return model::predict(m.model, q).aor_deg;
}

TEST_F(RefitLoopTest, RefitCoalescesBurstsAndKeepsPresetsApart) {
  ModelRegistry models;
  RefitLoop refits(*store_, models, 8);
  refits.start();
  std::vector<storage::ResultRecord> burst;
  for (double rpm : {5.0, 10.0, 20.0, 30.0})
    for (double mu_s : {0.2, 0.5, 0.8})
      for (double mu_r : {0.1, 0.35}) burst.push_back(synthetic(mu_s, mu_r, rpm));
  store_->results().insert_all(burst);
  for (int i = 0; i < 20; ++i) refits.schedule("quick");  // a burst of landings
  ASSERT_TRUE(wait_for([&] { return models.get("quick")->version > 0; }));
  std::this_thread::sleep_for(400ms);
  refits.stop();
  const auto versions = store_->model_versions().list("");
  ASSERT_EQ(versions.size(), 1u);  // one fit for the whole burst
  EXPECT_EQ(versions[0].preset, "quick");
  EXPECT_EQ(versions[0].n, 24);
  // The refitted model reproduces the data-generating law at a point between the data.
  EXPECT_NEAR(predicted(*models.get("quick"), 0.6, 0.25, 15), synthetic(0.6, 0.25, 15).aor_mean_deg,
              0.1);
  EXPECT_EQ(models.get("paper")->version, 0);
  EXPECT_EQ(models.get("tiny")->version, 0);
}

TEST_F(RefitLoopTest, TooFewResultsKeepTheReferenceModel) {
  ModelRegistry models;
  RefitLoop refits(*store_, models, 8);
  store_->results().insert_all({synthetic(0.5, 0.2, 10), synthetic(0.8, 0.35, 20)});
  EXPECT_FALSE(refits.refit("quick"));
  EXPECT_EQ(models.get("quick")->version, 0);
  EXPECT_TRUE(store_->model_versions().list("").empty());
}

TEST_F(RefitLoopTest, RefitCarriesAClosedLoopExtensionOntoTheNewFit) {
  ModelRegistry models;
  // An extended model: the reference form times (1 + k_h (humidity_pct - 50)), k_h = 0.002.
  auto extended = std::make_shared<ActiveModel>(*models.reference());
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

  RefitLoop refits(*store_, models, 8);
  std::vector<storage::ResultRecord> results;
  for (double rpm : {5.0, 10.0, 20.0, 30.0})
    for (double mu_s : {0.2, 0.5, 0.8})
      for (double mu_r : {0.1, 0.35}) results.push_back(synthetic(mu_s, mu_r, rpm));
  store_->results().insert_all(results);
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
  const auto versions = store_->model_versions().list("quick");
  ASSERT_EQ(versions.size(), 1u);
  EXPECT_EQ(versions[0].id, now->version);
  EXPECT_EQ(versions[0].n, 24);
}

TEST_F(RefitLoopTest, StoredModelIsReinstalledOnStart) {
  {
    ModelRegistry models;
      RefitLoop refits(*store_, models, 4);
    std::vector<storage::ResultRecord> data;
    for (double rpm : {5.0, 30.0})
      for (double mu_s : {0.2, 0.8})
        for (double mu_r : {0.1, 0.5}) data.push_back(synthetic(mu_s, mu_r, rpm));
    store_->results().insert_all(data);
    ASSERT_TRUE(refits.refit("quick"));
  }
  ModelRegistry fresh;
  RefitLoop again(*store_, fresh, 4);
  again.start();
  again.stop();
  EXPECT_EQ(fresh.get("quick")->version, store_->model_versions().latest("quick")->id);
  EXPECT_NEAR(predicted(*fresh.get("quick"), 0.6, 0.25, 15), synthetic(0.6, 0.25, 15).aor_mean_deg,
              0.2);
}

}  // namespace
}  // namespace repose::service
