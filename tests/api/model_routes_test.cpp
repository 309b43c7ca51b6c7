#include "api/model_routes.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

#include "api/system_routes.hpp"
#include "model/model_json.hpp"
#include "model/reference_models.hpp"
#include "service_fixture.hpp"

namespace repose::api {
namespace {

// The paper's eq. 3 with its printed coefficients, written out independently of model/.
double paper_eq3(double mu_s, double mu_r, double rpm, double diameter_m, double a = 19.07) {
  const double b = 0.82, c = 0.11, d = 0.35, e = 0.02, f = 1.37;
  const double w = rpm * 2.0 * std::numbers::pi / 60.0;
  const double fr = std::sqrt(w * w * diameter_m / (2.0 * 9.81));
  return a * (1 + b * fr) * (1 + f * mu_s * mu_s * (mu_r + c) / ((mu_s * mu_s + e) * (mu_r + d)));
}

class ModelRoutes : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_model_routes(router_, *context_);
    add_system_routes(router_, *context_, metrics_);
  }
};

TEST_F(ModelRoutes, PredictUsesReferenceModelVersionZero) {
  Response r = call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&drum_diameter_m=0.14");
  ASSERT_EQ(r.status, 200) << r.body;
  const auto j = nlohmann::json::parse(r.body);
  EXPECT_NEAR(j.at("aor_deg").get<double>(), paper_eq3(0.8, 0.35, 20, 0.14), 1e-6);
  EXPECT_EQ(j.at("model_version"), 0);
  EXPECT_EQ(j.at("preset"), "paper");
  EXPECT_FALSE(j.at("extrapolation").get<bool>());
  const auto ci = j.at("ci95_deg");
  EXPECT_LT(ci[0].get<double>(), j["aor_deg"].get<double>());
  EXPECT_GT(ci[1].get<double>(), j["aor_deg"].get<double>());
}

TEST_F(ModelRoutes, PredictSwitchesAtomicallyToAnInstalledModel) {
  auto active = std::make_shared<service::ActiveModel>(*models_.reference());
  active->version = 7;
  active->preset = "tiny";
  active->model.params[0] = 25.0;  // a
  models_.install(active);
  const auto tiny = nlohmann::json::parse(
      call("GET", "/v1/predict?mu_s=0.5&mu_r=0.2&rpm=10&drum_diameter_m=0.14&preset=tiny").body);
  EXPECT_EQ(tiny.at("model_version"), 7);
  EXPECT_NEAR(tiny.at("aor_deg").get<double>(), paper_eq3(0.5, 0.2, 10, 0.14, 25.0), 1e-6);
  // Other presets still answer with version 0: fidelities never mix.
  const auto paper =
      nlohmann::json::parse(call("GET", "/v1/predict?mu_s=0.5&mu_r=0.2&rpm=10").body);
  EXPECT_EQ(paper.at("model_version"), 0);
}

TEST_F(ModelRoutes, ACovariateTermNeedsItsQueryParameter) {
  auto active = std::make_shared<service::ActiveModel>(*models_.reference());
  active->version = 3;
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
  const std::string base = "/v1/predict?mu_s=0.5&mu_r=0.2&rpm=10&drum_diameter_m=0.14&preset=quick";
  Response missing = call("GET", base);
  EXPECT_EQ(missing.status, 400) << missing.body;
  EXPECT_EQ(nlohmann::json::parse(missing.body)["error"]["field"], "humidity_pct");
  Response ok = call("GET", base + "&humidity_pct=60");
  ASSERT_EQ(ok.status, 200) << ok.body;
  EXPECT_NEAR(nlohmann::json::parse(ok.body).at("aor_deg").get<double>(),
              paper_eq3(0.5, 0.2, 10, 0.14) * (1 + 0.01 * (60 - 50)), 1e-6);
  Response batch = call("POST", "/v1/predict",
                        R"({"preset":"quick","points":[{"mu_s":0.5,"mu_r":0.2,"rpm":10,)"
                        R"("drum_diameter_m":0.14,"humidity_pct":40}]})");
  ASSERT_EQ(batch.status, 200) << batch.body;
  EXPECT_NEAR(nlohmann::json::parse(batch.body)["predictions"][0]["aor_deg"].get<double>(),
              paper_eq3(0.5, 0.2, 10, 0.14) * 0.9, 1e-6);
}

TEST_F(ModelRoutes, PredictRejectsBadQueriesNamingTheField) {
  auto field = [&](const std::string& target, int status) {
    Response r = call("GET", target);
    EXPECT_EQ(r.status, status) << target << " " << r.body;
    return nlohmann::json::parse(r.body)["error"]["field"].get<std::string>();
  };
  EXPECT_EQ(field("/v1/predict?mu_s=0.5&mu_r=0.2", 400), "rpm");
  EXPECT_EQ(field("/v1/predict?mu_s=x&mu_r=0.2&rpm=10", 400), "mu_s");
  EXPECT_EQ(field("/v1/predict?mu_s=0.5&mu_r=11&rpm=10", 422), "mu_r");
  EXPECT_EQ(field("/v1/predict?mu_s=0.5&mu_r=0.2&rpm=1000", 422), "rpm");
  EXPECT_EQ(field("/v1/predict?mu_s=0.5&mu_r=0.2&rpm=10&drum_diameter_m=0", 422),
            "drum_diameter_m");
  EXPECT_EQ(field("/v1/predict?mu_s=0.5&mu_r=0.2&rpm=10&preset=huge", 422), "preset");
  EXPECT_EQ(field("/v1/predict?mu_s=0.5&mu_r=0.2&rpm=10&colour=red", 400), "colour");
}

TEST_F(ModelRoutes, BatchPredictMatchesSingleQueries) {
  Response r =
      call("POST", "/v1/predict",
           R"({"points":[{"mu_s":0.8,"mu_r":0.35,"rpm":5},{"mu_s":0.2,"mu_r":0.1,"rpm":30}]})");
  ASSERT_EQ(r.status, 200) << r.body;
  const auto j = nlohmann::json::parse(r.body);
  ASSERT_EQ(j.at("predictions").size(), 2u);
  EXPECT_NEAR(j["predictions"][0]["aor_deg"].get<double>(), paper_eq3(0.8, 0.35, 5, 0.14), 1e-6);
  EXPECT_NEAR(j["predictions"][1]["aor_deg"].get<double>(), paper_eq3(0.2, 0.1, 30, 0.14), 1e-6);
  // A bad value fails its point alone (tests/api/predict_batch_test.cpp has the rest).
  Response bad = call("POST", "/v1/predict", R"({"points":[{"mu_s":0.8,"mu_r":0.35,"rpm":-1}]})");
  ASSERT_EQ(bad.status, 200) << bad.body;
  EXPECT_EQ(nlohmann::json::parse(bad.body)["predictions"][0]["error"]["field"], "points[0].rpm");
}

TEST_F(ModelRoutes, RpmInverseRecoversTheSpeed) {
  const double target = paper_eq3(0.8, 0.35, 12, 0.14);
  Response r = call("GET", "/v1/predict/rpm?mu_s=0.8&mu_r=0.35&aor_deg=" + std::to_string(target));
  ASSERT_EQ(r.status, 200) << r.body;
  const auto j = nlohmann::json::parse(r.body);
  ASSERT_TRUE(j.at("reachable").get<bool>()) << r.body;
  EXPECT_NEAR(j.at("rpm").get<double>(), 12.0, 0.05);
}

// Stores a version of the paper model with a = `a` for `preset`, as a refit would.
std::int64_t store_version(storage::Store& store, const std::string& preset, double a) {
  model::Model m = *model::reference_model("paper");
  m.params[0] = a;
  const nlohmann::json doc = model::model_to_json(m);
  storage::ModelVersionRecord v;
  v.preset = preset;
  v.form = m.form.name;
  v.coefficients_json = doc.at("coefficients").dump();
  v.covariance_json = doc.at("covariance").dump();
  v.stderr_json = doc.at("stderr").dump();
  v.chi2_dof = 1.0;
  v.n = 10;
  v.domain_json = doc.at("domain").dump();
  v.model_json = doc.dump();
  return store.model_versions().insert(v).id;
}

TEST_F(ModelRoutes, PredictionsCanBePinnedToAModelVersion) {
  const auto v1 = store_version(*store_, "quick", 21.0);
  const auto v2 = store_version(*store_, "quick", 23.0);
  auto newest = std::make_shared<service::ActiveModel>(
      *service::active_from_record(*store_->model_versions().get(v2)));
  models_.install(newest);  // quick now answers with v2
  auto aor = [&](const std::string& target) {
    const Response r = call("GET", target);
    EXPECT_EQ(r.status, 200) << target << " " << r.body;
    return nlohmann::json::parse(r.body);
  };
  const std::string q = "/v1/predict?mu_s=0.5&mu_r=0.2&rpm=10&drum_diameter_m=0.14";
  EXPECT_EQ(aor(q + "&preset=quick").at("model_version"), v2);
  const auto pinned = aor(q + "&model_version=" + std::to_string(v1));
  EXPECT_EQ(pinned.at("model_version"), v1);
  EXPECT_EQ(pinned.at("preset"), "quick");
  EXPECT_NEAR(pinned.at("aor_deg").get<double>(), paper_eq3(0.5, 0.2, 10, 0.14, 21.0), 1e-6);
  EXPECT_NEAR(aor(q + "&preset=quick&model_version=0").at("aor_deg").get<double>(),
              paper_eq3(0.5, 0.2, 10, 0.14), 1e-6);
  // The batch, the speed inverse and the model route take the same pin.
  const Response batch =
      call("POST", "/v1/predict",
           R"({"model_version":)" + std::to_string(v1) +
               R"(,"points":[{"mu_s":0.5,"mu_r":0.2,"rpm":10,"drum_diameter_m":0.14}]})");
  ASSERT_EQ(batch.status, 200) << batch.body;
  EXPECT_NEAR(nlohmann::json::parse(batch.body)["predictions"][0]["aor_deg"].get<double>(),
              paper_eq3(0.5, 0.2, 10, 0.14, 21.0), 1e-6);
  EXPECT_EQ(aor("/v1/predict/rpm?mu_s=0.5&mu_r=0.2&aor_deg=30&model_version=" + std::to_string(v1))
                .at("model_version"),
            v1);
  EXPECT_EQ(aor("/v1/model?model_version=" + std::to_string(v1)).at("version"), v1);
  // Unknown versions are 404; a fit of another preset is 422.
  const Response unknown = call("GET", q + "&model_version=999");
  EXPECT_EQ(unknown.status, 404);
  EXPECT_EQ(nlohmann::json::parse(unknown.body)["error"]["field"], "model_version");
  EXPECT_EQ(call("GET", q + "&preset=tiny&model_version=" + std::to_string(v1)).status, 422);
  EXPECT_EQ(call("GET", q + "&model_version=-1").status, 422);
}

TEST_F(ModelRoutes, PredictionsEchoTheDrumAndFlagItsDomain) {
  // The paper model was fitted on the 14 cm drum only.
  const auto paper =
      nlohmann::json::parse(call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20").body);
  EXPECT_DOUBLE_EQ(paper.at("drum_diameter_m").get<double>(), 0.14);
  EXPECT_FALSE(paper.at("extrapolation").get<bool>());
  const auto wide = nlohmann::json::parse(
      call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&drum_diameter_m=1.0").body);
  EXPECT_DOUBLE_EQ(wide.at("drum_diameter_m").get<double>(), 1.0);
  EXPECT_TRUE(wide.at("extrapolation").get<bool>());
  // preset=tiny uses the tiny drum (8 cm), and says so.
  const auto tiny =
      nlohmann::json::parse(call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&preset=tiny").body);
  EXPECT_DOUBLE_EQ(tiny.at("drum_diameter_m").get<double>(), 0.08);
  EXPECT_TRUE(tiny.at("extrapolation").get<bool>());
  // ... and why: only the drum lies outside the paper model's domain (the 14 cm drum).
  EXPECT_EQ(tiny.at("outside_domain"), nlohmann::json::array({"drum_diameter_m"}));
  EXPECT_EQ(paper.at("outside_domain"), nlohmann::json::array());
  EXPECT_EQ(wide.at("outside_domain"), nlohmann::json::array({"froude", "drum_diameter_m"}));
}

TEST_F(ModelRoutes, RpmInverseFlagsAnAnswerOutsideTheFittedDomain) {
  const auto in =
      nlohmann::json::parse(call("GET", "/v1/predict/rpm?mu_s=0.8&mu_r=0.35&aor_deg=40").body);
  ASSERT_TRUE(in.at("reachable").get<bool>());
  EXPECT_FALSE(in.at("extrapolation").get<bool>());
  EXPECT_EQ(in.at("message"), "reachable");
  EXPECT_DOUBLE_EQ(in.at("drum_diameter_m").get<double>(), 0.14);
  // The paper domain ends at 30 rpm (Fr 0.27); 60 deg needs a far higher speed.
  const auto out = nlohmann::json::parse(
      call("GET", "/v1/predict/rpm?mu_s=0.8&mu_r=0.35&aor_deg=60&extrapolate=true").body);
  ASSERT_TRUE(out.at("reachable").get<bool>()) << out;
  EXPECT_GT(out.at("rpm").get<double>(), 30.0);
  EXPECT_TRUE(out.at("extrapolation").get<bool>());
  EXPECT_NE(out.at("message").get<std::string>().find("extrapolation"), std::string::npos);
  // Range ends are printed as the numbers they are.
  EXPECT_EQ(in.at("rpm_range")[0].dump(), "5.0");
  EXPECT_EQ(in.at("rpm_range")[1].dump(), "30.0");
}

TEST_F(ModelRoutes, CalibrateFindsConsistentFrictions) {
  nlohmann::json body = {{"measurements", nlohmann::json::array()}, {"prior_mu_s", 0.8}};
  for (double rpm : {5.0, 10.0, 20.0, 30.0}) {
    body["measurements"].push_back(
        {{"rpm", rpm}, {"aor_deg", paper_eq3(0.8, 0.35, rpm, 0.14)}, {"aor_sd_deg", 0.3}});
  }
  Response r = call("POST", "/v1/calibrate", body.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  const auto j = nlohmann::json::parse(r.body);
  ASSERT_TRUE(j.at("found").get<bool>());
  EXPECT_NEAR(j["chosen"]["mu_s"].get<double>(), 0.8, 0.02);
  EXPECT_LE(j["chosen"]["mu_r_lo"].get<double>(), 0.35);
  EXPECT_GE(j["chosen"]["mu_r_hi"].get<double>(), 0.35);
}

TEST_F(ModelRoutes, ModelAndVersionsDescribeTheReference) {
  const auto m = nlohmann::json::parse(call("GET", "/v1/model").body);
  EXPECT_EQ(m.at("version"), 0);
  EXPECT_NEAR(m.at("coefficients").at("a").get<double>(), 19.07, 1e-9);
  EXPECT_TRUE(m.contains("stderr"));
  EXPECT_TRUE(m.contains("domain"));
  const auto v = nlohmann::json::parse(call("GET", "/v1/model/versions").body);
  ASSERT_EQ(v.at("versions").size(), 1u);
  EXPECT_EQ(v["versions"][0]["version"], 0);
}

TEST_F(ModelRoutes, HealthMetricsAndOpenApi) {
  EXPECT_EQ(nlohmann::json::parse(call("GET", "/v1/health").body).at("status"), "ok");
  metrics_.record("GET", "/v1/predict", 200, 0.0003);
  Response m = call("GET", "/metrics");
  EXPECT_EQ(m.content_type.rfind("text/plain", 0), 0u);
  EXPECT_NE(m.body.find("repose_jobs{status=\"queued\"} 0"), std::string::npos);
  EXPECT_NE(m.body.find("repose_queue_depth 0"), std::string::npos);
  EXPECT_NE(m.body.find("repose_http_requests_total{method=\"GET\",route=\"/v1/predict\",status="
                        "\"200\"} 1"),
            std::string::npos);
  EXPECT_NE(m.body.find("repose_http_request_duration_seconds_bucket{le=\"0.0005\"} 1"),
            std::string::npos);
  const auto doc = nlohmann::json::parse(call("GET", "/openapi.json").body);
  for (const auto& route : router_.routes()) {
    EXPECT_TRUE(doc["paths"].contains(route.pattern)) << route.pattern;
  }
}

TEST_F(ModelRoutes, MetricsKeepOneLabelForEveryUnregisteredMethod) {
  // Issue 30 item 4: 1,500 distinct 10 KB method names made /metrics 15 MB.
  for (int i = 0; i < 1500; ++i) {
    metrics_.record(std::string(10000, 'X') + std::to_string(i), "unmatched", 405, 0.0001);
  }
  metrics_.record("DELETE", "/v1/jobs/{id}", 200, 0.0001);
  const std::string body = call("GET", "/metrics").body;
  EXPECT_LT(body.size(), 20000u);
  EXPECT_NE(body.find("repose_http_requests_total{method=\"other\",route=\"unmatched\",status="
                      "\"405\"} 1500"),
            std::string::npos);
  EXPECT_NE(body.find("method=\"DELETE\""), std::string::npos);
}

}  // namespace
}  // namespace repose::api
