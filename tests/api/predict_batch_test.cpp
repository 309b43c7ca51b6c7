// Issue 34 items 4 and 5 at POST /v1/predict: a batch answers point by point (one bad point no
// longer fails the whole batch), a request malformed as a whole is still refused, the drum is
// drum_diameter_m in every route, and GET and POST write numbers the same way.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "api/model_routes.hpp"
#include "tests/api/error_body.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

class PredictBatch : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_model_routes(router_, *context_);
  }
  json post(const std::string& body, int status = 200) {
    const Response r = call("POST", "/v1/predict", body);
    EXPECT_EQ(r.status, status) << body << " -> " << r.body;
    return json::parse(r.body);
  }
};

TEST_F(PredictBatch, ABadPointCarriesItsErrorAndTheOthersTheirPredictions) {
  const json j = post(R"({"points":[)"
                      R"({"mu_s":0.8,"mu_r":0.35,"rpm":20},)"                   // fine
                      R"({"mu_s":0,"mu_r":0,"rpm":200,"drum_diameter_m":10},)"  // Fr >= 1
                      R"({"mu_s":11,"mu_r":0.35,"rpm":20},)"                    // range
                      R"({"mu_s":0.8,"mu_r":0.35},)"                            // no rpm
                      R"({"mu_s":0.8,"mu_r":"x","rpm":20},)"                    // no number
                      R"({"mu_s":0.2,"mu_r":0.1,"rpm":30}]})");                 // fine
  ASSERT_EQ(j.at("predictions").size(), 6u);
  EXPECT_EQ(j.at("n"), 6);
  EXPECT_EQ(j.at("n_failed"), 4);
  const json& p = j["predictions"];
  for (int i : {0, 5}) {
    EXPECT_FALSE(p[i].contains("error")) << p[i];
    EXPECT_GT(p[i].at("aor_deg").get<double>(), 30.0) << p[i];
  }
  const struct {
    int i;
    const char* code;
    const char* field;
  } failed[] = {{1, "not_physical", "points[1].rpm"},
                {2, "out_of_range", "points[2].mu_s"},
                {3, "bad_request", "points[3].rpm"},
                {4, "bad_request", "points[4].mu_r"}};
  for (const auto& f : failed) {
    ASSERT_TRUE(p[f.i].contains("error")) << p[f.i];
    EXPECT_EQ(p[f.i].size(), 1u) << p[f.i];  // the error alone, no half prediction
    EXPECT_EQ(p[f.i]["error"].at("code"), f.code) << p[f.i];
    EXPECT_EQ(p[f.i]["error"].at("field"), f.field) << p[f.i];
    EXPECT_FALSE(p[f.i]["error"].at("message").get<std::string>().empty());
  }
  EXPECT_EQ(p[2]["error"]["message"], "points[2].mu_s = 11 is outside the allowed range [0, 10]");
  // The same points one by one answer the same numbers.
  const json single = json::parse(call("GET", "/v1/predict?mu_s=0.2&mu_r=0.1&rpm=30").body);
  EXPECT_EQ(p[5].at("aor_deg"), single.at("aor_deg"));
}

TEST_F(PredictBatch, ARequestMalformedAsAWholeIsStillRefused) {
  EXPECT_EQ(error_of(call("POST", "/v1/predict", R"({"points":5})")).at("field"), "points");
  EXPECT_EQ(call("POST", "/v1/predict", R"({"points":5})").status, 400);
  EXPECT_EQ(call("POST", "/v1/predict", R"({"points":[5]})").status, 400);
  const Response unknown =
      call("POST", "/v1/predict", R"({"points":[{"mu_s":0.8,"mu_r":0.35,"rpm":20,"colour":1}]})");
  EXPECT_EQ(unknown.status, 400);
  EXPECT_EQ(error_of(unknown).at("code"), "unknown_field");
  EXPECT_EQ(error_of(unknown).at("field"), "points[0].colour");
  EXPECT_EQ(call("POST", "/v1/predict", R"({"preset":"huge","points":[]})").status, 422);
  EXPECT_EQ(call("POST", "/v1/predict", R"({"model_version":99,"points":[]})").status, 404);
  std::string many = R"({"points":[)";
  for (std::size_t i = 0; i <= kMaxBatchPoints; ++i)
    many += std::string(i ? "," : "") + R"({"mu_s":0.5,"mu_r":0.1,"rpm":20})";
  EXPECT_EQ(call("POST", "/v1/predict", many + "]}").status, 422);
}

TEST_F(PredictBatch, TheDrumIsDrumDiameterMInEveryRoute) {
  // Answers and calibrate said drum_diameter_m, predict took diameter_m: one name now.
  const json get =
      json::parse(call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&drum_diameter_m=0.2").body);
  EXPECT_DOUBLE_EQ(get.at("drum_diameter_m").get<double>(), 0.2);
  const json batch =
      post(R"({"points":[{"mu_s":0.8,"mu_r":0.35,"rpm":20,"drum_diameter_m":0.2}]})");
  EXPECT_EQ(batch["predictions"][0].at("aor_deg"), get.at("aor_deg"));
  const json rpm = json::parse(
      call("GET", "/v1/predict/rpm?mu_s=0.8&mu_r=0.35&aor_deg=40&drum_diameter_m=0.2").body);
  EXPECT_DOUBLE_EQ(rpm.at("drum_diameter_m").get<double>(), 0.2);
  const Response old = call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&diameter_m=0.2");
  EXPECT_EQ(old.status, 400);
  EXPECT_EQ(error_of(old).at("field"), "diameter_m");
}

// The text of `key`'s value in a JSON object's text, as written (no re-serialisation).
std::string written(const std::string& body, const std::string& key) {
  const std::string tag = "\"" + key + "\":";
  const auto at = body.find(tag);
  if (at == std::string::npos) return {};
  const auto from = at + tag.size();
  return body.substr(from, body.find_first_of(",}", from) - from);
}

TEST_F(PredictBatch, GetAndPostWriteTheSameNumbersAsTheShortestExactDecimals) {
  // GET wrote %.10g (40.89994256) while POST wrote the double exactly; both write the shortest
  // decimal that reads back as the same double now.
  for (const char* q : {"mu_s=0.8&mu_r=0.35&rpm=20", "mu_s=0.05&mu_r=0.9&rpm=3.3",
                        "mu_s=1.7&mu_r=0.01&rpm=55&drum_diameter_m=0.31"}) {
    const std::string get = call("GET", std::string("/v1/predict?") + q).body;
    json point = json::object();
    for (const std::string kv : {"mu_s", "mu_r", "rpm", "drum_diameter_m"}) {
      const std::string text = std::string("&") + q;
      const auto at = text.find("&" + kv + "=");
      if (at == std::string::npos) continue;
      const auto from = at + kv.size() + 2;
      point[kv] = std::stod(text.substr(from, text.find('&', from) - from));
    }
    const Response post = call("POST", "/v1/predict", json{{"points", {point}}}.dump());
    ASSERT_EQ(post.status, 200) << post.body;
    const json got = json::parse(get);
    for (const char* key : {"aor_deg", "se_mean_deg", "froude", "drum_diameter_m"}) {
      const std::string text = written(get, key);
      ASSERT_FALSE(text.empty()) << key << " " << get;
      EXPECT_EQ(text, written(post.body, key)) << q << " " << key;
      // Shortest: one significant digit fewer no longer reads back as the same double (the old
      // %.10g text was both shorter than exact and, for aor_deg, not the double).
      const double v = got.at(key).get<double>();
      std::string mantissa;  // its significant digits
      for (char c : text.substr(0, text.find_first_of("eE")))
        if (std::isdigit(c)) mantissa += c;
      mantissa.erase(0, mantissa.find_first_not_of('0'));
      mantissa.erase(mantissa.find_last_not_of('0') + 1);
      const int digits = static_cast<int>(mantissa.size());
      if (digits > 1) {
        char fewer[400];
        std::snprintf(fewer, sizeof fewer, "%.*g", digits - 1, v);
        EXPECT_NE(std::strtod(fewer, nullptr), v) << q << " " << key << " " << text;
      }
    }
  }
}

}  // namespace
}  // namespace repose::api
