// Issue 32 through the service: the closed loop on a preset's own stored results
// (GET /v1/diagnosis?results=PRESET, POST /v1/model/extend {"results"}), the extended form
// answering predictions, intervals, rpm inversion and calibration, and a refit on landing keeping
// the extended form; and `repose diagnose` on the coarse study (a copy of docs/data/study.csv as
// of issue 32, 58 runs) finding its friction-dependent speed factor.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "api/diagnosis_routes.hpp"
#include "api/model_routes.hpp"
#include "model/diagnosis.hpp"
#include "model/fit.hpp"
#include "model/measurements_csv.hpp"
#include "model/predict.hpp"
#include "service/refit/refit_loop.hpp"
#include "tests/api/service_fixture.hpp"
#include "tests/model/coupling_synthetic.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

// The speed slope's truth in coupling_synthetic.hpp: 0.82 (1 + 0.4 (0.55 - mu_s) / 0.45).
double truth(double mu_s, double mu_r, double rpm) {
  const double fr = model::froude_from_rpm(rpm, 0.14);
  const double b = 0.82 * (1.0 + 0.4 * (0.55 - mu_s) / 0.45);
  const double s2 = mu_s * mu_s;
  return 19.07 * (1 + b * fr) * (1 + 1.37 * s2 * (mu_r + 0.11) / ((s2 + 0.02) * (mu_r + 0.35)));
}

class DiagnosisResults : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_diagnosis_routes(router_, *context_);
    add_model_routes(router_, *context_);
  }
  // The generated study-shaped results stored as `quick` results.
  void store_results(std::size_t n, std::uint64_t seed) {
    const auto c = model::testing::make_study_set(
        {.n = n, .seed = seed, .coupling = model::testing::Coupling::kMuS});
    std::vector<storage::ResultRecord> rows;
    for (std::size_t i = 0; i < n; ++i) {
      storage::ResultRecord r;
      r.source = "import:test";
      r.preset = "quick";
      r.rpm = c.numeric[0][i];
      r.mu_s = c.numeric[1][i];
      r.mu_r = c.numeric[2][i];
      r.aor_mean_deg = c.numeric[3][i];
      r.aor_sd_deg = c.numeric[4][i];
      r.aor_std_deg = 1.0;
      r.drum_diameter_m = 0.14;
      r.steady = true;
      r.engine_version = "test";
      r.contact_law = "test";
      rows.push_back(r);
    }
    store_->results().insert_all(rows);
  }
};

bool names(const json& effect, const std::string& v) {
  for (const auto& x : effect.at("variables"))
    if (x == v) return true;
  return false;
}

TEST_F(DiagnosisResults, APresetsResultsAreDiagnosedAndExtendTheModel) {
  EXPECT_EQ(call("GET", "/v1/diagnosis?results=quick").status, 422);  // none stored yet
  store_results(56, 4);
  // Against eq. 3 refit to the results: the refit loop, which would have made such a fit the
  // serving model (the default baseline), does not run in this fixture.
  const Response d = call("GET", "/v1/diagnosis?results=quick&baseline=refit");
  ASSERT_EQ(d.status, 200) << d.body;
  const json dj = json::parse(d.body);
  EXPECT_EQ(dj.at("results"), "quick");
  EXPECT_EQ(dj.at("n"), 56);
  // Which stored result each row is, in row order: the page joins residuals to results by it.
  std::vector<std::int64_t> stored;
  for (const auto& r : store_->results().list("quick", 1000, 0)) stored.push_back(r.id);
  EXPECT_EQ(dj.at("result_ids").get<std::vector<std::int64_t>>(), stored);
  ASSERT_FALSE(dj.at("effect").is_null()) << dj.at("verdict");
  EXPECT_TRUE(names(dj["effect"], "froude") && names(dj["effect"], "mu_s")) << dj["effect"];
  EXPECT_LT(dj["after"]["cv_rmse_deg"].get<double>(),
            0.5 * dj["before"]["cv_rmse_deg"].get<double>());
  EXPECT_EQ(call("GET", "/v1/diagnosis").status, 400);
  EXPECT_EQ(call("GET", "/v1/diagnosis?results=quick&dataset=x").status, 400);
  EXPECT_EQ(call("GET", "/v1/diagnosis?results=nope").status, 422);  // not a preset

  const Response e = call("POST", "/v1/model/extend",
                          R"({"results":"quick","preset":"quick","baseline":"refit"})");
  ASSERT_EQ(e.status, 201) << e.body;
  const json ej = json::parse(e.body);
  EXPECT_TRUE(ej.at("extension_id").is_null());
  const auto active = models_.get("quick");
  EXPECT_EQ(active->version, ej.at("model_version").get<std::int64_t>());
  EXPECT_FALSE(model::speed_separable(active->model.form));

  // Predictions use it: between the runs the extended model is close to the truth at a low and
  // a high friction, where eq. 3 refit to the same results misses by more.
  const auto set = model::testing::make_study_set(
      {.n = 56, .seed = 4, .coupling = model::testing::Coupling::kMuS});
  model::FitOptions fo;
  const model::Model eq3 =
      model::fit(model::base_form(), model::measurements_from_columns(set).rows, fo);
  double err_ext = 0.0, err_eq3 = 0.0;
  for (double mu_s : {0.06, 0.8}) {
    for (double rpm : {6.0, 28.0}) {
      std::ostringstream q;
      q << "/v1/predict?preset=quick&drum_diameter_m=0.14&mu_r=0.4&mu_s=" << mu_s << "&rpm=" << rpm;
      const Response p = call("GET", q.str());
      ASSERT_EQ(p.status, 200) << p.body;
      const json pj = json::parse(p.body);
      EXPECT_EQ(pj.at("model_version"), ej.at("model_version"));
      const double aor = pj.at("aor_deg").get<double>();
      EXPECT_LT(pj["ci95_deg"][0].get<double>(), aor);
      EXPECT_GT(pj["pi95_deg"][1].get<double>(), pj["ci95_deg"][1].get<double>());
      err_ext = std::max(err_ext, std::abs(aor - truth(mu_s, 0.4, rpm)));
      model::Observation o;
      o.mu_s = mu_s;
      o.mu_r = 0.4;
      o.froude = model::froude_from_rpm(rpm, 0.14);
      err_eq3 = std::max(err_eq3, std::abs(model::predict(eq3, o).aor_deg - truth(mu_s, 0.4, rpm)));
    }
  }
  EXPECT_LT(err_ext, 0.35);
  EXPECT_GT(err_eq3, 2.0 * err_ext);

  // The rpm inversion reads the extended form: its answer predicts the target.
  const Response inv = call(
      "GET", "/v1/predict/rpm?preset=quick&drum_diameter_m=0.14&mu_s=0.06&mu_r=0.4&aor_deg=26");
  ASSERT_EQ(inv.status, 200) << inv.body;
  const json ij = json::parse(inv.body);
  ASSERT_TRUE(ij.at("reachable").get<bool>()) << ij;
  model::Observation at;
  at.mu_s = 0.06;
  at.mu_r = 0.4;
  at.froude = ij.at("froude").get<double>();
  EXPECT_NEAR(model::predict(active->model, at).aor_deg, 26.0, 0.01);

  // Calibration with the extended form: two speeds of the truth at mu_s 0.8, mu_r 0.4.
  std::ostringstream cal;
  cal << R"({"preset":"quick","drum_diameter_m":0.14,"measurements":[{"rpm":6,"aor_deg":)"
      << truth(0.8, 0.4, 6) << R"(,"aor_sd_deg":0.2},{"rpm":28,"aor_deg":)" << truth(0.8, 0.4, 28)
      << R"(,"aor_sd_deg":0.2}]})";
  const Response c = call("POST", "/v1/calibrate", cal.str());
  ASSERT_EQ(c.status, 200) << c.body;
  EXPECT_TRUE(json::parse(c.body).at("found").get<bool>()) << c.body;
}

TEST_F(DiagnosisResults, ARefitOnLandingKeepsTheExtendedForm) {
  store_results(48, 5);
  ASSERT_EQ(
      call("POST", "/v1/model/extend", R"({"results":"quick","preset":"quick","baseline":"refit"})")
          .status,
      201);
  const auto extended = models_.get("quick");
  store_results(40, 6);  // more results land
  service::RefitLoop refits(*store_, models_, 8);
  ASSERT_TRUE(refits.refit("quick"));
  const auto now = models_.get("quick");
  EXPECT_GT(now->version, extended->version);
  ASSERT_EQ(now->model.form.terms.size(), extended->model.form.terms.size());
  for (std::size_t i = 0; i < now->model.form.terms.size(); ++i)
    EXPECT_EQ(now->model.form.terms[i].kind, extended->model.form.terms[i].kind);
  EXPECT_EQ(now->model.stats.n, 88u);
  // Every coefficient was refitted to all 88 results: the residual scatter is the noise's.
  EXPECT_LT(now->model.stats.rmse_deg, 0.3);
  const std::string k = now->model.form.terms[0].coefficient;
  EXPECT_NE(now->model.param(k), extended->model.param(k));
}

TEST(CoarseStudy, TheSpeedFactorDependsOnMuS) {
  std::ifstream in(REPOSE_TEST_DATA_DIR "/coarse_study_58.csv");
  std::stringstream text;
  text << in.rdbuf();
  const model::MeasurementSet set = model::parse_measurements_csv(text.str());
  ASSERT_EQ(set.size(), 58u);
  const model::DiagnosisReport r = model::diagnose(set, model::refit_baseline());
  ASSERT_FALSE(r.effects.empty()) << r.verdict;
  const auto& v = r.effects.front().candidate.variables;
  EXPECT_NE(std::find(v.begin(), v.end(), "froude"), v.end()) << r.verdict;
  EXPECT_NE(std::find(v.begin(), v.end(), "mu_s"), v.end()) << r.verdict;
  // The issue's figures: 0.98 deg with eq. 3, at most 0.65 with the coupling.
  EXPECT_GT(r.before.cv_rmse_deg, 0.9);
  EXPECT_LE(r.after.cv_rmse_deg, 0.65) << r.verdict;
}

}  // namespace
}  // namespace repose::api
