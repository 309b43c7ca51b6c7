// The closed-loop routes without sockets: datasets stored only when valid, the diagnosis of a
// stored dataset, and an extension stored with its before/after figures and installed as the
// preset's model version; a diagnosis beyond the cost limits refused before any fit, and one
// whose request is stopped answered 503. The effect tracing here runs against the base form refit
// to the data (baseline=refit): the default baseline, the serving model held fixed, is
// tests/api/diagnosis_serving_test.cpp's.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <random>
#include <set>
#include <sstream>
#include <stop_token>
#include <tuple>

#include "service/diagnosis_limits.hpp"
#include "api/diagnosis_routes.hpp"
#include "api/model_routes.hpp"
#include "model/observation.hpp"
#include "tests/api/error_body.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

class DiagnosisRoutes : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_diagnosis_routes(router_, *context_);
    add_model_routes(router_, *context_);
  }
  Response post_csv(const std::string& name, const std::string& csv) {
    Request r;
    r.method = "POST";
    EXPECT_TRUE(parse_target("/v1/measurements?name=" + name, &r));
    r.content_type = "text/csv";
    r.body = csv;
    return router_.dispatch(r);
  }
};

// 30 measurements whose AoR rises 4 % over the humidity range, among an unrelated column.
std::string humid_csv() {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::ostringstream s;
  s << "rpm,mu_s,mu_r,aor_deg,aor_sd_deg,humidity_pct,temperature_c,lot\n";
  for (int i = 0; i < 30; ++i) {
    const double rpm = 2 + 43 * u(rng), h = 20 + 60 * u(rng), t = 15 + 20 * u(rng);
    const double fr = model::froude_from_rpm(rpm, 0.14);
    const double aor = 35.88 * (1 + 0.616 * fr) * (1 + 0.04 * (h - 50) / 30) + noise(rng);
    s << rpm << ",0.8,0.35," << aor << ",0.3," << h << "," << t << ",lot" << i % 3 << "\n";
  }
  return s.str();
}

// 60 measurements with two effects at once, 4 % over the humidity range and 4 % over the
// temperature range, and (when `outliers`) rows 10, 20 and 30 shifted by +-8 deg.
std::string two_effect_csv(bool outliers) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::ostringstream s;
  s << "rpm,mu_s,mu_r,aor_deg,aor_sd_deg,humidity_pct,temperature_c\n";
  for (int i = 1; i <= 60; ++i) {
    const double rpm = 2 + 43 * u(rng), h = 20 + 60 * u(rng), t = 15 + 20 * u(rng);
    const double fr = model::froude_from_rpm(rpm, 0.14);
    double aor = 35.88 * (1 + 0.616 * fr) * (1 + 0.04 * (h - 50) / 30) *
                     (1 + (outliers ? 0.0 : 0.04) * (t - 25) / 10) +
                 noise(rng);
    if (outliers && i % 10 == 0 && i <= 30) aor += i == 20 ? -8.0 : 8.0;
    s << rpm << ",0.8,0.35," << aor << ",0.3," << h << "," << t << "\n";
  }
  return s.str();
}

TEST_F(DiagnosisRoutes, SeveralEffectsAreDiagnosedAndExtended) {
  ASSERT_EQ(post_csv("two", two_effect_csv(false)).status, 201);
  const Response d = call("GET", "/v1/diagnosis?dataset=two&baseline=refit");
  ASSERT_EQ(d.status, 200) << d.body;
  const json dj = json::parse(d.body);
  ASSERT_EQ(dj.at("effects").size(), 2u) << dj.at("verdict");
  EXPECT_EQ(dj["effect"], dj["effects"][0]);
  // Both columns named, one effect each (the shape may be a line or a hinge near one end).
  std::set<std::string> named;
  for (const auto& e : dj["effects"]) {
    ASSERT_EQ(e.at("variables").size(), 1u) << e;
    named.insert(e["variables"][0].get<std::string>());
  }
  EXPECT_EQ(named, (std::set<std::string>{"humidity_pct", "temperature_c"}));
  EXPECT_EQ(dj["effects"][1]["step"], 2);
  EXPECT_EQ(dj["remaining"]["verdict"], "consistent with noise");
  EXPECT_TRUE(dj["outliers"].empty());
  EXPECT_EQ(dj["model"]["form"]["terms"].size(), 2u);

  const Response e =
      call("POST", "/v1/model/extend", R"({"dataset":"two","preset":"quick","baseline":"refit"})");
  ASSERT_EQ(e.status, 201) << e.body;
  EXPECT_EQ(json::parse(e.body).at("effects").size(), 2u);
  EXPECT_EQ(models_.get("quick")->model.form.terms.size(), 2u);
  auto& datasets = store_->datasets();
  const auto ext = datasets.list_extensions(datasets.get("two")->id);
  ASSERT_EQ(ext.size(), 1u);
  EXPECT_EQ(ext[0].term, dj["effects"][0]["term"].get<std::string>() + "+" +
                             dj["effects"][1]["term"].get<std::string>());
}

TEST_F(DiagnosisRoutes, OutliersAreListedAndExcludedOnRequest) {
  ASSERT_EQ(post_csv("gross", two_effect_csv(true)).status, 201);
  const json all = json::parse(call("GET", "/v1/diagnosis?dataset=gross&baseline=refit").body);
  std::vector<int> rows;
  for (const auto& o : all.at("outliers")) rows.push_back(o.at("row").get<int>());
  EXPECT_EQ(rows, (std::vector<int>{10, 20, 30})) << all.at("verdict");
  EXPECT_TRUE(all.at("excluded_rows").empty());
  const Response ex =
      call("GET", "/v1/diagnosis?dataset=gross&baseline=refit&exclude_outliers=true");
  ASSERT_EQ(ex.status, 200) << ex.body;
  const json clean = json::parse(ex.body);
  EXPECT_EQ(clean.at("excluded_rows"), json::array({10, 20, 30}));
  EXPECT_EQ(clean.at("n"), 57);
  EXPECT_EQ(clean.at("effects").size(), 1u) << clean.at("verdict");  // humidity only
  EXPECT_EQ(call("GET", "/v1/diagnosis?dataset=gross&exclude_outliers=yes").status, 400);
  EXPECT_EQ(
      call("POST", "/v1/model/extend", R"({"dataset":"gross","exclude_outliers":"yes"})").status,
      400);
  const Response e = call("POST", "/v1/model/extend",
                          R"({"dataset":"gross","baseline":"refit","exclude_outliers":true})");
  ASSERT_EQ(e.status, 201) << e.body;
  EXPECT_EQ(json::parse(e.body).at("excluded_rows"), json::array({10, 20, 30}));
}

TEST_F(DiagnosisRoutes, StoresOnlyValidDatasets) {
  EXPECT_EQ(post_csv("a", humid_csv()).status, 201);
  EXPECT_EQ(post_csv("a", humid_csv()).status, 409);
  const Response bad = post_csv("b", "rpm,mu_s,mu_r,aor_deg\n5,0.8,0.35,37\n10,0.8,0.35,nan\n");
  EXPECT_EQ(bad.status, 400);
  EXPECT_NE(bad.body.find("line 3"), std::string::npos) << bad.body;
  EXPECT_EQ(post_csv("c", "rpm,mu_s,mu_r\n5,0.8,0.35\n").status, 400);
  const Response js = call("POST", "/v1/measurements",
                           R"({"name":"j","mu_s":0.8,"mu_r":0.35,"rows":[)"
                           R"({"rpm":5,"aor_deg":37.2},{"rpm":10,"aor_deg":37.9},)"
                           R"({"rpm":20,"aor_deg":40.3},{"rpm":30,"aor_deg":42.7}]})");
  EXPECT_EQ(js.status, 201) << js.body;
  const json list = json::parse(call("GET", "/v1/measurements").body);
  ASSERT_EQ(list.at("datasets").size(), 2u);  // a and j; the bad ones left nothing behind
  EXPECT_EQ(list["datasets"][0]["columns"]["covariates"],
            json::array({"humidity_pct", "temperature_c"}));
}

TEST_F(DiagnosisRoutes, OneDatasetsRowsComeColumnByColumn) {
  ASSERT_EQ(post_csv("humid", humid_csv()).status, 201);
  const Response r = call("GET", "/v1/measurements/humid");
  ASSERT_EQ(r.status, 200) << r.body;
  const json d = json::parse(r.body);
  EXPECT_EQ(d["n"], 30);
  EXPECT_EQ(d["covariates"], json::array({"humidity_pct", "temperature_c"}));
  for (const char* column : {"aor_deg", "froude", "rpm", "mu_s", "mu_r", "drum_diameter_m",
                             "aor_sd_deg", "humidity_pct", "temperature_c"})
    EXPECT_EQ(d["columns"][column].size(), 30u) << column;
  EXPECT_EQ(d["labels"]["lot"][1], "lot1");
  const double rpm = d["columns"]["rpm"][0];
  EXPECT_NEAR(d["columns"]["froude"][0].get<double>(), model::froude_from_rpm(rpm, 0.14), 1e-12);
  EXPECT_DOUBLE_EQ(d["columns"]["mu_s"][0].get<double>(), 0.8);
  const Response missing = call("GET", "/v1/measurements/nope");
  EXPECT_EQ(missing.status, 404);
  EXPECT_EQ(json::parse(missing.body)["error"]["field"], "name");
}

TEST_F(DiagnosisRoutes, DiagnosisAndExtension) {
  ASSERT_EQ(post_csv("plant", humid_csv()).status, 201);
  const Response d = call("GET", "/v1/diagnosis?dataset=plant&baseline=refit");
  ASSERT_EQ(d.status, 200) << d.body;
  const json dj = json::parse(d.body);
  ASSERT_FALSE(dj.at("effect").is_null()) << dj.at("verdict");
  EXPECT_EQ(dj["effect"]["variables"], json::array({"humidity_pct"}));
  EXPECT_LT(dj["after"]["cv_rmse_deg"].get<double>(),
            0.75 * dj["before"]["cv_rmse_deg"].get<double>());
  EXPECT_EQ(call("GET", "/v1/diagnosis?dataset=nope").status, 404);
  EXPECT_EQ(call("GET", "/v1/diagnosis?dataset=plant&baseline=magic").status, 422);

  const Response e = call("POST", "/v1/model/extend",
                          R"({"dataset":"plant","preset":"quick","baseline":"refit"})");
  ASSERT_EQ(e.status, 201) << e.body;
  const json ej = json::parse(e.body);
  const auto active = models_.get("quick");
  EXPECT_EQ(active->version, ej.at("model_version").get<std::int64_t>());
  ASSERT_EQ(active->model.form.terms.size(), 1u);
  EXPECT_EQ(active->model.form.terms[0].x, "humidity_pct");
  ASSERT_EQ(store_->model_versions().list("quick").size(), 1u);
  auto& datasets = store_->datasets();
  const auto ext = datasets.list_extensions(datasets.get("plant")->id);
  ASSERT_EQ(ext.size(), 1u);
  EXPECT_EQ(ext[0].term, "linear(humidity_pct)");
  EXPECT_EQ(json::parse(ext[0].before_json).at("cv_rmse_deg"), dj["before"]["cv_rmse_deg"]);
}

TEST_F(DiagnosisRoutes, CalibrationWithACovariateModelReadsTheCovariate) {
  // Issue 30 item 5: calibrating against a model with a covariate term answered 500.
  ASSERT_EQ(post_csv("plant", humid_csv()).status, 201);
  const Response e = call("POST", "/v1/model/extend",
                          R"({"dataset":"plant","preset":"quick","baseline":"refit"})");
  ASSERT_EQ(e.status, 201) << e.body;
  const auto version = json::parse(e.body).at("model_version").get<std::int64_t>();
  const std::string without = R"({"preset":"quick","measurements":[{"rpm":5,"aor_deg":37.3},
      {"rpm":20,"aor_deg":40.3}]})";
  const Response missing = call("POST", "/v1/calibrate", without);
  EXPECT_EQ(missing.status, 400) << missing.body;
  EXPECT_EQ(json::parse(missing.body)["error"]["field"], "measurements[0].humidity_pct");
  const std::string with = R"({"preset":"quick","measurements":[
      {"rpm":5,"aor_deg":37.3,"humidity_pct":50},{"rpm":20,"aor_deg":40.3,"humidity_pct":50}]})";
  const Response ok = call("POST", "/v1/calibrate", with);
  ASSERT_EQ(ok.status, 200) << ok.body;
  EXPECT_TRUE(json::parse(ok.body).at("found").get<bool>());
  const std::string points =
      R"(,"measurements":[{"rpm":5,"aor_deg":37.3},{"rpm":20,"aor_deg":40.3}]})";
  const Response pinned =
      call("POST", "/v1/calibrate", R"({"model_version":)" + std::to_string(version) + points);
  EXPECT_EQ(pinned.status, 400) << pinned.body;
  const Response paper = call("POST", "/v1/calibrate", R"({"model_version":0)" + points);
  EXPECT_EQ(paper.status, 200) << paper.body;
}

// Issue 30 item 10: a message quoting a name with a NUL in it ended at the NUL.
TEST_F(DiagnosisRoutes, AnErrorMessageKeepsTheWholeNameItQuotes) {
  const Response r = call("GET", "/v1/measurements/hum%00x");
  EXPECT_EQ(r.status, 404);
  EXPECT_EQ(json::parse(r.body)["error"]["message"].get<std::string>(),
            std::string("no dataset named 'hum\0x'", 24));
}

TEST_F(DiagnosisRoutes, NoEffectStoresNoVersion) {
  ASSERT_EQ(post_csv("t4",
                     "rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n5,0.8,0.35,37.25,0.33\n"
                     "10,0.8,0.35,37.94,1.4\n20,0.8,0.35,40.28,0.67\n30,0.8,0.35,42.71,0.91\n")
                .status,
            201);
  // Nothing to adopt: no effect, and the refit it could adopt instead is turned down.
  const Response e = call("POST", "/v1/model/extend", R"({"dataset":"t4","allow_refit":false})");
  EXPECT_EQ(e.status, 422) << e.body;
  EXPECT_EQ(error_of(e).at("code"), "no_effect");
  EXPECT_TRUE(store_->model_versions().list("").empty());
  EXPECT_EQ(models_.get("paper")->version, 0);
}

// `rows` measurements with `covariates` uniform covariate columns, the AoR rising with the first.
std::string wide_csv(int rows, int covariates) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::ostringstream s;
  s << "rpm,mu_s,mu_r,aor_deg,aor_sd_deg";
  for (int c = 0; c < covariates; ++c) s << ",c" << c;
  s << "\n";
  for (int i = 0; i < rows; ++i) {
    std::ostringstream cells;
    double first = 0.0;
    for (int c = 0; c < covariates; ++c) {
      const double x = u(rng);
      if (c == 0) first = x;
      cells << "," << x;
    }
    const double rpm = 5 + 25.0 * i / (rows - 1);
    s << rpm << ",0.8,0.35," << 36 + 0.1 * rpm + 4 * first << ",0.3" << cells.str() << "\n";
  }
  return s.str();
}

// 40 rows with 80 covariates: 11,099 candidate tests, 7 MB and seconds of CPU on the old code;
// now refused before any fit, by both routes that diagnose, naming both limits.
TEST_F(DiagnosisRoutes, AWideDiagnosisIsRefusedBeforeAnyFitNamingTheLimit) {
  ASSERT_EQ(post_csv("wide", wide_csv(40, 80)).status, 201);
  const auto started = std::chrono::steady_clock::now();
  const Response d = call("GET", "/v1/diagnosis?dataset=wide&baseline=refit");
  // 0.04 s in a release build; the old code took 8 s there. The bound leaves room for sanitizers.
  EXPECT_LT(std::chrono::steady_clock::now() - started, 2s);
  ASSERT_EQ(d.status, 422) << d.body;
  const json err = error_of(d);
  EXPECT_EQ(err.at("code"), "too_costly");
  EXPECT_EQ(err.at("field"), "dataset");
  const std::string message = err.at("message");
  EXPECT_NE(message.find("11099 candidate tests to 40 rows"), std::string::npos) << message;
  EXPECT_NE(message.find(std::to_string(service::kMaxDiagnosisTests) + " tests"), std::string::npos);
  EXPECT_NE(message.find(std::to_string(service::kMaxDiagnosisRowFits) + " row-fits"), std::string::npos);

  const Response e = call("POST", "/v1/model/extend", R"({"dataset":"wide","baseline":"refit"})");
  EXPECT_EQ(e.status, 422) << e.body;
  EXPECT_EQ(error_of(e).at("code"), "too_costly");
  EXPECT_TRUE(store_->model_versions().list("").empty());
}

// Rows count as well as covariates: 600 rows without covariates exceed the row-fits limit.
TEST_F(DiagnosisRoutes, ManyRowsAreRefusedByTheRowFitsLimit) {
  ASSERT_EQ(post_csv("long", wide_csv(600, 0)).status, 201);
  const Response d = call("GET", "/v1/diagnosis?dataset=long");
  ASSERT_EQ(d.status, 422) << d.body;
  EXPECT_EQ(error_of(d).at("code"), "too_costly");
  ASSERT_EQ(post_csv("within", wide_csv(100, 10)).status, 201);  // within them: answered
  EXPECT_EQ(call("GET", "/v1/diagnosis?dataset=within").status, 200);
}

// A request whose stop token is requested (the client left, the server stops) ends with 503
// cancelled and stores nothing.
TEST_F(DiagnosisRoutes, AStoppedRequestAnswers503AndStoresNothing) {
  ASSERT_EQ(post_csv("plant", humid_csv()).status, 201);
  std::stop_source stop;
  stop.request_stop();
  for (const auto& [method, target, body] :
       {std::tuple<std::string, std::string, std::string>{"GET", "/v1/diagnosis?dataset=plant", ""},
        {"POST", "/v1/model/extend", R"({"dataset":"plant"})"}}) {
    Request r;
    r.method = method;
    ASSERT_TRUE(parse_target(target, &r));
    r.body = body;
    r.stop = stop.get_token();
    const Response a = router_.dispatch(r);
    EXPECT_EQ(a.status, 503) << method << " " << a.body;
    EXPECT_EQ(error_of(a).at("code"), "cancelled");
  }
  EXPECT_TRUE(store_->model_versions().list("").empty());
}

}  // namespace
}  // namespace repose::api
