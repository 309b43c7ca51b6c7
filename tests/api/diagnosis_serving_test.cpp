// Issue 34 item 3: the closed loop answers "how wrong is my model, and what do I do?". A
// diagnosis compares by default with the model that answers predictions and states that
// comparison in every answer; its verdict comes with a plain next step; an extension adopts a
// refit when no effect term is supported; calibrate reads a stored dataset; a calibration from
// one measurement warns. The data are the paper's Table 4 (docs/closed-loop.md).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "api/diagnosis_routes.hpp"
#include "api/model_routes.hpp"
#include "model/observation.hpp"
#include "model/predict.hpp"
#include "service/model_registry.hpp"
#include "tests/api/error_body.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

// ../shared/reference/table4_measured.csv: four speeds at mu_s 0.8, mu_r 0.35.
constexpr const char* kTable4 =
    "rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n5,0.8,0.35,37.25,0.33\n10,0.8,0.35,37.94,1.40\n"
    "20,0.8,0.35,40.28,0.67\n30,0.8,0.35,42.71,0.91\n";

class DiagnosisServing : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_model_routes(router_, *context_);
    add_diagnosis_routes(router_, *context_);
  }
  void store(const std::string& name, const std::string& csv) {
    Request r;
    r.method = "POST";
    ASSERT_TRUE(parse_target("/v1/measurements?name=" + name, &r));
    r.content_type = "text/csv";
    r.body = csv;
    ASSERT_EQ(router_.dispatch(r).status, 201);
  }
  json get(const std::string& target) {
    const Response r = call("GET", target);
    EXPECT_EQ(r.status, 200) << target << " " << r.body;
    return json::parse(r.body);
  }
};

TEST_F(DiagnosisServing, ByDefaultTheDiagnosisComparesWithTheModelThatAnswers) {
  store("table4", kTable4);
  // It compared with a refit of a and b (rmse 0.20 before and after): against the paper model
  // that answers, the bias is -0.38 deg and the rmse 0.54 deg.
  const json d = get("/v1/diagnosis?dataset=table4");
  EXPECT_EQ(d.at("baseline"), "current");
  EXPECT_NEAR(d["before"]["bias_deg"].get<double>(), -0.383, 0.005);
  EXPECT_NEAR(d["before"]["rmse_deg"].get<double>(), 0.545, 0.005);
  EXPECT_EQ(d["serving"]["model_version"], 0);
  EXPECT_EQ(d["serving"]["preset"], "paper");
  EXPECT_EQ(d["serving"]["figures"]["bias_deg"], d["before"]["bias_deg"]);
  // Whatever the baseline, the answer states the serving model's error.
  const json refit = get("/v1/diagnosis?dataset=table4&baseline=refit");
  EXPECT_NEAR(refit["before"]["rmse_deg"].get<double>(), 0.204, 0.005);
  EXPECT_EQ(refit["serving"]["figures"]["bias_deg"], d["before"]["bias_deg"]);
  const json& r = d["serving"]["refit"];
  EXPECT_EQ(r.at("free_parameters"), json::array({"a", "b"}));
  EXPECT_NEAR(r["figures"]["cv_rmse_deg"].get<double>(), 0.41, 0.01);
}

TEST_F(DiagnosisServing, TheVerdictComesWithAPlainNextStep) {
  store("table4", kTable4);
  // The verdict was statistics only ("best hinge(froude): Bonferroni p 0.202 >= alpha 0.01").
  // Table 4 lies within its stated errors of the paper model (bias -0.38 +- 0.46 deg, chi2 p
  // 0.70): nothing is asked for, and the advice says so with the numbers and both remedies.
  const json step = get("/v1/diagnosis?dataset=table4").at("next_step");
  EXPECT_EQ(step.at("action"), "none");
  EXPECT_TRUE(step.at("request").is_null());
  const std::string advice = step.at("advice");
  for (const char* part : {"bias of -0.38 deg", "RMSE of 0.54 deg", "agrees",
                           "POST /v1/model/extend {\"dataset\":\"table4\",\"preset\":\"paper\"}",
                           "POST /v1/calibrate {\"dataset\":\"table4\""})
    EXPECT_NE(advice.find(part), std::string::npos) << part << ": " << advice;
}

// Four speeds of the paper model itself at mu_s 0.8, mu_r 0.35 (and 0.5, 0.2 when `two`), each
// `offset_deg` high, with scatter of +-0.05 deg and a stated sd of 0.3 deg.
std::string on_the_model(double offset_deg, bool two = false) {
  std::ostringstream s;
  s << "rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n";
  int i = 0;
  for (const auto& [mu_s, mu_r] :
       two ? std::vector<std::pair<double, double>>{{0.8, 0.35}, {0.5, 0.2}}
           : std::vector<std::pair<double, double>>{{0.8, 0.35}}) {
    for (double rpm : {5.0, 10.0, 20.0, 30.0}) {
      const double fr = model::froude_from_rpm(rpm, 0.14), s2 = mu_s * mu_s;
      const double aor =
          19.07 * (1 + 0.82 * fr) * (1 + 1.37 * s2 * (mu_r + 0.11) / ((s2 + 0.02) * (mu_r + 0.35)));
      s << rpm << "," << mu_s << "," << mu_r << "," << aor + offset_deg + (i++ % 2 ? 0.05 : -0.05)
        << ",0.3\n";
    }
  }
  return s.str();
}

TEST_F(DiagnosisServing, ABiasedModelAsksForACalibrationOrARefit) {
  store("agrees", on_the_model(0.0));
  EXPECT_EQ(get("/v1/diagnosis?dataset=agrees").at("next_step").at("action"), "none");
  // One material 2 deg above the model (13 standard errors): its frictions first.
  store("high", on_the_model(2.0));
  const json high = get("/v1/diagnosis?dataset=high").at("next_step");
  EXPECT_EQ(high.at("action"), "calibrate") << high;
  EXPECT_EQ(high["request"]["path"], "/v1/calibrate");
  EXPECT_EQ(high["request"]["body"], json({{"dataset", "high"}, {"preset", "paper"}}));
  EXPECT_NE(high.at("advice").get<std::string>().find("bias of 2.00 deg"), std::string::npos)
      << high;
  // Two materials both 2 deg high: not one material's frictions; the model's level is refit.
  store("both", on_the_model(2.0, true));
  const json both = get("/v1/diagnosis?dataset=both").at("next_step");
  EXPECT_EQ(both.at("action"), "extend") << both;
  EXPECT_EQ(both["request"]["body"]["baseline"], "current");
  // Against a refit baseline no effect remains, but the serving model is still 2 deg off and a
  // refit of its parameters predicts better: refit.
  const json refit = get("/v1/diagnosis?dataset=both&baseline=refit").at("next_step");
  EXPECT_EQ(refit.at("action"), "refit") << refit;
  EXPECT_EQ(refit["request"]["path"], "/v1/model/extend");
  EXPECT_EQ(refit["request"]["body"], json({{"dataset", "both"}, {"preset", "paper"}}));
}

TEST_F(DiagnosisServing, AnExtensionAdoptsABetterRefitWhenNoEffectIsSupported) {
  store("table4", kTable4);
  // It answered 422 no_effect, so the better refit could not be adopted.
  const Response e = call("POST", "/v1/model/extend", R"({"dataset":"table4"})");
  ASSERT_EQ(e.status, 201) << e.body;
  const json j = json::parse(e.body);
  EXPECT_EQ(j.at("adopted"), "refit");
  EXPECT_TRUE(j.at("effects").empty());
  EXPECT_LT(j["after"]["cv_rmse_deg"].get<double>(),
            0.95 * j["before"]["cv_rmse_deg"].get<double>());
  EXPECT_NE(j.at("note").get<std::string>().find("next refit"), std::string::npos);
  const auto active = models_.get("paper");
  EXPECT_EQ(active->version, j.at("model_version").get<std::int64_t>());
  EXPECT_NEAR(active->model.param("a"), 19.31, 0.05);  // docs/closed-loop.md's refit
  EXPECT_NEAR(active->model.param("b"), 0.665, 0.01);
  auto& datasets = store_->datasets();
  const auto ext = datasets.list_extensions(datasets.get("table4")->id);
  ASSERT_EQ(ext.size(), 1u);
  EXPECT_EQ(ext[0].term, "refit(a,b)");
  // Diagnosed again, the serving model is the adopted one and nothing is left to do.
  const json again = get("/v1/diagnosis?dataset=table4");
  EXPECT_EQ(again["serving"]["model_version"], j.at("model_version"));
  EXPECT_EQ(again["next_step"]["action"], "none");
  const Response twice = call("POST", "/v1/model/extend", R"({"dataset":"table4"})");
  EXPECT_EQ(twice.status, 422) << twice.body;
  EXPECT_EQ(error_of(twice).at("code"), "no_effect");
  EXPECT_NE(error_of(twice).at("message").get<std::string>().find("predicts no better"),
            std::string::npos);
}

TEST_F(DiagnosisServing, AServingModelTheDataCannotFeedIsSaidSoNotRefused) {
  // The paper model extended by a humidity term answers for quick; Table 4 has no humidity.
  auto active = std::make_shared<service::ActiveModel>(*models_.reference());
  active->version = 5;
  active->preset = "quick";
  model::Term humidity;
  humidity.coefficient = "k_h";
  humidity.kind = model::TermKind::kLinear;
  humidity.x = "humidity_pct";
  humidity.x0 = 50.0;
  active->model.form.terms.push_back(humidity);
  Eigen::VectorXd p(7);
  p << active->model.params, 0.01;
  active->model.params = p;
  active->model.covariance = Eigen::MatrixXd::Zero(7, 7);
  active->model.fixed.assign(7, false);
  active->model.at_bound.assign(7, false);
  models_.install(active);
  store("table4", kTable4);
  // Against it the diagnosis cannot run (422), but against a refit baseline it can, and says
  // why the serving model is not compared.
  EXPECT_EQ(call("GET", "/v1/diagnosis?dataset=table4&preset=quick").status, 422);
  const json d = get("/v1/diagnosis?dataset=table4&preset=quick&baseline=refit");
  EXPECT_TRUE(d["serving"]["figures"].is_null());
  EXPECT_NE(d["serving"]["unavailable"].get<std::string>().find("humidity_pct"), std::string::npos);
  EXPECT_EQ(d["next_step"]["action"], "none");
}

TEST_F(DiagnosisServing, CalibrateReadsAStoredDatasetByName) {
  store("table4", kTable4);
  // It was 400 unknown_field: the rows had to be sent again.
  const Response named = call("POST", "/v1/calibrate", R"({"dataset":"table4"})");
  ASSERT_EQ(named.status, 200) << named.body;
  const Response listed =
      call("POST", "/v1/calibrate",
           R"({"measurements":[{"rpm":5,"aor_deg":37.25,"aor_sd_deg":0.33},)"
           R"({"rpm":10,"aor_deg":37.94,"aor_sd_deg":1.4},{"rpm":20,"aor_deg":40.28,)"
           R"("aor_sd_deg":0.67},{"rpm":30,"aor_deg":42.71,"aor_sd_deg":0.91}]})");
  ASSERT_EQ(listed.status, 200) << listed.body;
  const json a = json::parse(named.body), b = json::parse(listed.body);
  EXPECT_EQ(a.at("dataset"), "table4");
  EXPECT_EQ(a.at("n"), 4);
  EXPECT_EQ(a.at("chosen"), b.at("chosen"));
  EXPECT_EQ(a.at("chi2_min"), b.at("chi2_min"));
  EXPECT_EQ(call("POST", "/v1/calibrate", R"({"dataset":"nope"})").status, 404);
  const Response both = call("POST", "/v1/calibrate",
                             R"({"dataset":"table4","measurements":[{"rpm":5,"aor_deg":37}]})");
  EXPECT_EQ(both.status, 400) << both.body;
  const Response drum =
      call("POST", "/v1/calibrate", R"({"dataset":"table4","drum_diameter_m":0.2})");
  EXPECT_EQ(drum.status, 400) << drum.body;
  EXPECT_EQ(error_of(drum).at("field"), "drum_diameter_m");
}

TEST_F(DiagnosisServing, ACalibrationFromOneMeasurementWarnsThatNothingTestsIt) {
  // It answered found: true with dof 0 and no warning.
  const Response one = call("POST", "/v1/calibrate",
                            R"({"measurements":[{"rpm":10,"aor_deg":38,"aor_sd_deg":0.5}]})");
  ASSERT_EQ(one.status, 200) << one.body;
  const json j = json::parse(one.body);
  EXPECT_EQ(j.at("dof"), 0);
  ASSERT_EQ(j.at("warnings").size(), 1u) << j;
  EXPECT_NE(j["warnings"][0].get<std::string>().find("dof 0"), std::string::npos);
  store("table4", kTable4);
  EXPECT_TRUE(json::parse(call("POST", "/v1/calibrate", R"({"dataset":"table4"})").body)
                  .at("warnings")
                  .empty());
}

}  // namespace
}  // namespace repose::api
