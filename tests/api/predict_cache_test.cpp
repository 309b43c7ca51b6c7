// Issue 35: GET /v1/predict's answer cache (api/predict_cache.hpp) answers what the route
// computes, byte for byte, for the same normalized query, and never across a model change: a
// refit installed for the preset, or another pinned model_version, computes the answer anew.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <memory>
#include <string>

#include "api/model_routes.hpp"
#include "api/predict_cache.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

class PredictCache : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_model_routes(router_, *context_);
  }
};

TEST_F(PredictCache, TheSameNormalizedQueryGetsTheComputedAnswer) {
  const Response first = call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20");
  const Response again = call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20");
  const Response reordered = call("GET", "/v1/predict?rpm=20&mu_r=0.35&mu_s=0.8");
  ASSERT_EQ(first.status, 200) << first.body;
  EXPECT_EQ(again.body, first.body);
  EXPECT_EQ(again.etag, first.etag);
  EXPECT_EQ(reordered.body, first.body);
  // What a cache that never hits answers: the same point through the batch's writer.
  const auto batch = nlohmann::json::parse(
      call("POST", "/v1/predict", R"({"points":[{"mu_s":0.8,"mu_r":0.35,"rpm":20}]})").body);
  const auto single = nlohmann::json::parse(first.body);
  for (const char* key : {"aor_deg", "ci95_deg", "pi95_deg", "se_mean_deg", "froude"})
    EXPECT_EQ(single.at(key), batch["predictions"][0].at(key)) << key;
  Request r;
  ASSERT_TRUE(parse_target("/v1/predict?rpm=20&mu_s=0.8&mu_r=0.35", &r));
  EXPECT_EQ(normalized_query(r), "mu_r=0.35&mu_s=0.8&rpm=20&");
  // An error is not remembered: the same query after a good one, and the other way round.
  EXPECT_EQ(call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&colour=1").status, 400);
  EXPECT_EQ(call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20").body, first.body);
}

TEST_F(PredictCache, ARefitOrAnotherPinnedVersionIsNeverAnsweredFromTheCache) {
  const std::string tiny = "/v1/predict?mu_s=0.5&mu_r=0.2&rpm=10&preset=tiny";
  const auto before = nlohmann::json::parse(call("GET", tiny).body);
  EXPECT_EQ(before.at("model_version"), 0);
  auto refit = std::make_shared<service::ActiveModel>(*models_.reference());
  refit->version = 7;
  refit->preset = "tiny";
  refit->model.params[0] = 25.0;
  models_.install(refit);
  const auto after = nlohmann::json::parse(call("GET", tiny).body);
  EXPECT_EQ(after.at("model_version"), 7);
  EXPECT_NE(after.at("aor_deg"), before.at("aor_deg"));
  // Pinned to version 0 while tiny answers with 7: the reference model's answer.
  const auto pinned = nlohmann::json::parse(call("GET", tiny + "&model_version=0").body);
  EXPECT_EQ(pinned.at("model_version"), 0);
  EXPECT_EQ(pinned.at("aor_deg"), before.at("aor_deg"));
  // And once more a refit of the refit.
  auto second = std::make_shared<service::ActiveModel>(*refit);
  second->version = 8;
  second->model.params[0] = 26.0;
  models_.install(second);
  const auto latest = nlohmann::json::parse(call("GET", tiny).body);
  EXPECT_EQ(latest.at("model_version"), 8);
  EXPECT_NE(latest.at("aor_deg"), after.at("aor_deg"));
}

}  // namespace
}  // namespace repose::api
