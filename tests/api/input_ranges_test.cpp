// Issue 34 item 5: one range per quantity. Every place the OpenAPI document states a quantity's
// range (job spec, predict, calibrate, sweep box, measured datasets) states the one of
// quantities/input_ranges.hpp, every route words a range error alike, and an error's code is one
// of the documented codes.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "api/diagnosis_routes.hpp"
#include "api/error_codes.hpp"
#include "api/job_routes.hpp"
#include "api/model_routes.hpp"
#include "api/openapi.hpp"
#include "api/result_routes.hpp"
#include "api/sweep_routes.hpp"
#include "quantities/input_ranges.hpp"
#include "tests/api/error_body.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

class InputRanges : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_job_routes(router_, *context_);
    add_sweep_routes(router_, *context_);
    add_result_routes(router_, *context_);
    add_model_routes(router_, *context_);
    add_diagnosis_routes(router_, *context_);
    doc_ = openapi_document(router_, "test");
  }
  json body(const std::string& path) {
    return doc_["paths"][path]["post"]["requestBody"]["content"]["application/json"]["schema"];
  }
  json query(const std::string& path, const std::string& name) {
    for (const json& p : doc_["paths"][path]["get"]["parameters"])
      if (p["name"] == name) return p["schema"];
    return nullptr;
  }
  json doc_;
};

// The schema states exactly the quantity's range, its open ends as exclusive bounds.
void expect_range(const json& s, const quantities::InputRange& q, const std::string& where) {
  ASSERT_TRUE(s.is_object()) << where;
  EXPECT_EQ(s.value(q.lo_open ? "exclusiveMinimum" : "minimum", json()), q.lo) << where << s;
  EXPECT_EQ(s.value(q.hi_open ? "exclusiveMaximum" : "maximum", json()), q.hi) << where << s;
}

TEST_F(InputRanges, EveryRouteDocumentsAQuantityWithItsOneRange) {
  using namespace quantities;
  const json spec = doc_["components"]["schemas"]["Spec"]["properties"];
  const json point = body("/v1/predict")["properties"]["points"]["items"]["properties"];
  const json calibrate = body("/v1/calibrate")["properties"];
  const json measurement = calibrate["measurements"]["items"]["properties"];
  const json dataset = body("/v1/measurements")["properties"];
  const json box = body("/v1/sweeps")["properties"]["box"]["properties"];
  // mu_s: up to 10 in jobs and 2 in predict before.
  for (const auto& [where, s] : std::vector<std::pair<std::string, json>>{
           {"spec", spec["mu_s"]},
           {"GET predict", query("/v1/predict", "mu_s")},
           {"GET predict/rpm", query("/v1/predict/rpm", "mu_s")},
           {"POST predict", point["mu_s"]},
           {"measurements", dataset["mu_s"]}})
    expect_range(s, kMuS, "mu_s " + where);
  EXPECT_EQ(box["mu_s_hi"]["maximum"], kMuS.hi);
  expect_range(spec["mu_r"], kMuR, "mu_r spec");
  expect_range(point["mu_r"], kMuR, "mu_r predict");
  for (const auto& [where, s] : std::vector<std::pair<std::string, json>>{
           {"spec", spec["drum_diameter_m"]},
           {"GET predict", query("/v1/predict", "drum_diameter_m")},
           {"POST predict", point["drum_diameter_m"]},
           {"calibrate", calibrate["drum_diameter_m"]},
           {"measurements", dataset["drum_diameter_m"]}})
    expect_range(s, kDrumDiameterM, "drum_diameter_m " + where);
  for (const auto& [where, s] :
       std::vector<std::pair<std::string, json>>{{"spec", spec["rpm"]},
                                                 {"GET predict", query("/v1/predict", "rpm")},
                                                 {"POST predict", point["rpm"]},
                                                 {"calibrate", measurement["rpm"]}})
    expect_range(s, kRpm, "rpm " + where);
  EXPECT_EQ(box["rpm_lo"]["minimum"], kRpm.lo);
  expect_range(query("/v1/predict/rpm", "aor_deg"), kAorDeg, "aor_deg predict/rpm");
  expect_range(measurement["aor_deg"], kAorDeg, "aor_deg calibrate");
  expect_range(measurement["aor_sd_deg"], kAorSdDeg, "aor_sd_deg calibrate");
}

TEST_F(InputRanges, EveryRouteWordsARangeErrorAlike) {
  // "mu_s must be in [0, 2]" (predict) and "mu_s = 11 is outside the allowed range [0, 10]"
  // (jobs) before: one wording, naming the value, now.
  const std::string expected = "mu_s = 11 is outside the allowed range [0, 10]";
  const Response job = call("POST", "/v1/jobs", R"({"preset":"tiny","mu_s":11})");
  ASSERT_EQ(job.status, 422) << job.body;
  EXPECT_EQ(error_of(job).at("message"), expected);
  const Response get = call("GET", "/v1/predict?mu_s=11&mu_r=0.3&rpm=20");
  ASSERT_EQ(get.status, 422) << get.body;
  EXPECT_EQ(error_of(get).at("message"), expected);
  const Response sweep = call("POST", "/v1/sweeps",
                              R"({"preset":"tiny","design":"sobol","n":2,"box":{"mu_s_hi":11}})");
  ASSERT_EQ(sweep.status, 422) << sweep.body;
  EXPECT_EQ(error_of(sweep).at("message"), "box.mu_s_hi = 11 is outside the allowed range [0, 10]");
  Request csv;
  csv.method = "POST";
  ASSERT_TRUE(parse_target("/v1/results/import?preset=quick", &csv));
  csv.content_type = "text/csv";
  csv.body = "rpm,mu_s,mu_r,aor_deg\n10,11,0.2,35\n";
  const Response import = router_.dispatch(csv);
  ASSERT_EQ(import.status, 400) << import.body;
  EXPECT_NE(error_of(import).at("message").get<std::string>().find(expected), std::string::npos)
      << import.body;
  const Response limit = call("POST", "/v1/jobs", R"({"preset":"tiny","rpm":0})");
  EXPECT_EQ(error_of(limit).at("message"), "rpm = 0 is outside the allowed range [0.1, 200]");
  const Response aor = call("GET", "/v1/predict/rpm?mu_s=0.8&mu_r=0.3&aor_deg=90");
  EXPECT_EQ(error_of(aor).at("message"), "aor_deg = 90 is outside the allowed range (0, 90)");
}

TEST_F(InputRanges, TheErrorCodeIsAnEnumOfTheCodeTable) {
  const json code =
      doc_["components"]["schemas"]["Error"]["properties"]["error"]["properties"]["code"];
  ASSERT_TRUE(code.contains("enum")) << code;
  EXPECT_EQ(code["enum"], json(error_code_names()));
  for (const char* c : {"out_of_range", "not_physical", "no_effect", "bad_request", "too_costly"})
    EXPECT_NE(std::find(code["enum"].begin(), code["enum"].end(), c), code["enum"].end()) << c;
}

}  // namespace
}  // namespace repose::api
