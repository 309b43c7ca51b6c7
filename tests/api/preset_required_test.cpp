// Issue 34 item 2: a job or sweep without a preset is refused with the presets and their cost
// (it was silently queued as a minutes-long `quick` run), and nothing is queued. (A job stored
// before the preset was required runs its stored resolved spec: tests/server/job_spec_test.cpp.)
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/job_routes.hpp"
#include "api/sweep_routes.hpp"
#include "engine/drum/spec.hpp"
#include "spec/spec_json.hpp"
#include "tests/api/error_body.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

class PresetRequired : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_job_routes(router_, *context_);
    add_sweep_routes(router_, *context_);
  }
  // The refusal of `body` posted to `path`: 400 bad_request naming `field` and listing every
  // preset with its particle count and cost.
  void expect_refused(const std::string& path, const std::string& body, const std::string& field) {
    const Response r = call("POST", path, body);
    ASSERT_EQ(r.status, 400) << path << " " << body << " -> " << r.body;
    const json e = error_of(r);
    EXPECT_EQ(e.at("code"), "bad_request");
    EXPECT_EQ(e.at("field"), field);
    const std::string message = e.at("message");
    for (const std::string& preset : engine::preset_names())
      EXPECT_NE(message.find(preset + " ("), std::string::npos) << preset << ": " << message;
    EXPECT_NE(message.find("particles"), std::string::npos) << message;
    EXPECT_NE(message.find("particle-steps"), std::string::npos) << message;
  }
};

TEST_F(PresetRequired, AJobWithoutAPresetIsRefusedListingThePresetsAndTheirCost) {
  expect_refused("/v1/jobs", R"({"mu_s":0.5})", "preset");
  expect_refused("/v1/jobs", R"({"mu_s":0.5,"force":true})", "preset");
  // A resolved spec needs no preset's values, but a job's preset is its fidelity label.
  engine::DrumSpec quick;
  ASSERT_TRUE(engine::preset_spec("quick", &quick));
  expect_refused("/v1/jobs", spec::spec_to_json(quick).dump(), "preset");
  EXPECT_EQ(store_->jobs().list(std::nullopt, 10, 0).size(), 0u);  // nothing was queued
  const Response ok = call("POST", "/v1/jobs", R"({"preset":"tiny","mu_s":0.5})");
  EXPECT_EQ(ok.status, 202) << ok.body;
  EXPECT_EQ(json::parse(ok.body).at("preset"), "tiny");
}

TEST_F(PresetRequired, ASweepNamesItsPresetAtTheTopOrInItsBase) {
  const std::string grid = R"("grid":{"mu_s":[0.3],"mu_r":[0.1],"rpm":[20]})";
  expect_refused("/v1/sweeps", "{" + grid + "}", "preset");
  expect_refused("/v1/sweeps", R"({"base":{"mu_s":0.4},)" + grid + "}", "preset");
  EXPECT_EQ(store_->jobs().list(std::nullopt, 10, 0).size(), 0u);
  EXPECT_EQ(call("POST", "/v1/sweeps", R"({"base":{"preset":"tiny"},)" + grid + "}").status, 202);
  EXPECT_EQ(call("POST", "/v1/sweeps", R"({"preset":"tiny",)" + grid + "}").status, 202);
}

TEST_F(PresetRequired, TheJobSchemaRequiresThePreset) {
  // The OpenAPI body schema of POST /v1/jobs says so too (the generated client requires it).
  Router router;
  add_job_routes(router, *context_);
  for (const Route& route : router.routes()) {
    if (route.method != "POST" || route.pattern != "/v1/jobs") continue;
    const json& schema = route.doc.body.at(0).schema;
    EXPECT_EQ(schema.at("required"), json::array({"preset"}));
    EXPECT_FALSE(schema["properties"]["preset"].contains("default"));
  }
}

}  // namespace
}  // namespace repose::api
