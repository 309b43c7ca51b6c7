// GET /v1/presets on the whole service router: every preset the engine knows with its drum,
// particles and stored results, and the preset each route takes when a request names none, as
// the handlers themselves resolve it.
#include "api/preset_routes.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "api/diagnosis_routes.hpp"
#include "api/job_routes.hpp"
#include "api/model_routes.hpp"
#include "api/presets.hpp"
#include "api/result_routes.hpp"
#include "api/sweep_routes.hpp"
#include "api/system_routes.hpp"
#include "engine/drum/spec.hpp"
#include "service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

class PresetRoutes : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_job_routes(router_, *context_);
    add_sweep_routes(router_, *context_);
    add_result_routes(router_, *context_);
    add_model_routes(router_, *context_);
    add_diagnosis_routes(router_, *context_);
    add_preset_routes(router_, *context_);
    add_system_routes(router_, *context_, metrics_);
  }
  json presets() {
    const Response r = call("GET", "/v1/presets");
    EXPECT_EQ(r.status, 200) << r.body;
    return json::parse(r.body);
  }
  static const json& named(const json& list, const std::string& name) {
    for (const json& p : list.at("presets"))
      if (p.at("name") == name) return p;
    static const json none;
    ADD_FAILURE() << "no preset " << name;
    return none;
  }
};

TEST_F(PresetRoutes, ListsEveryPresetOfTheEngineWithItsDrumAndParticles) {
  const json list = presets();
  std::vector<std::string> names;
  for (const json& p : list.at("presets")) names.push_back(p.at("name"));
  EXPECT_EQ(names, engine::preset_names());
  EXPECT_NE(std::find(names.begin(), names.end(), "coarse"), names.end());
  for (const std::string& name : names) {
    const json& p = named(list, name);
    engine::DrumSpec spec;
    ASSERT_TRUE(engine::preset_spec(name, &spec));
    EXPECT_FALSE(p.at("purpose").get<std::string>().empty()) << name;
    EXPECT_DOUBLE_EQ(p.at("drum_diameter_m").get<double>(), spec.drum_diameter_m) << name;
    EXPECT_GT(p.at("n_particles_estimate").get<std::int64_t>(), 0) << name;
    EXPECT_EQ(p.at("n_results"), 0) << name;
  }
  // Table 1's d50 (904.6 um) times each preset's scale; tiny is the 8 cm drum.
  EXPECT_NEAR(named(list, "paper").at("d50_m").get<double>(), 5 * 904.6e-6, 1e-9);
  EXPECT_NEAR(named(list, "coarse").at("d50_m").get<double>(), 8 * 904.6e-6, 1e-9);
  EXPECT_DOUBLE_EQ(named(list, "tiny").at("drum_diameter_m").get<double>(), 0.08);
  EXPECT_EQ(named(list, "paper").at("mode"), "fixed");
  EXPECT_EQ(named(list, "coarse").at("mode"), "auto");
  // Fewer particles, fewer particle-steps: coarse is far cheaper than quick.
  EXPECT_LT(named(list, "coarse").at("max_particle_steps").get<double>(),
            named(list, "quick").at("max_particle_steps").get<double>());
}

TEST_F(PresetRoutes, CountsStoredResultsPerPreset) {
  storage::ResultRecord r;
  r.source = "import:test";
  r.preset = "coarse";
  r.rpm = 20;
  r.mu_s = 0.5;
  r.mu_r = 0.1;
  r.aor_mean_deg = 35;
  r.drum_diameter_m = 0.14;
  r.steady = true;
  r.engine_version = "test";
  r.contact_law = "test";
  store_->results().insert_all({r, r, r});
  const json list = presets();
  EXPECT_EQ(named(list, "coarse").at("n_results"), 3);
  EXPECT_EQ(named(list, "paper").at("n_results"), 0);
}

TEST_F(PresetRoutes, RouteDefaultsAreWhatTheHandlersUse) {
  const json list = presets();
  auto default_of = [&](const std::string& method, const std::string& path) -> std::string {
    for (const json& d : list.at("route_defaults"))
      if (d.at("method") == method && d.at("path") == path) return d.at("preset");
    return "";
  };
  EXPECT_EQ(default_of("GET", "/v1/model"), default_preset(PresetUse::kModel));
  EXPECT_EQ(default_of("GET", "/v1/predict"), default_preset(PresetUse::kModel));
  EXPECT_EQ(default_of("GET", "/v1/diagnosis"), default_preset(PresetUse::kModel));
  EXPECT_EQ(default_of("GET", "/v1/results"), "");  // a filter: no default
  EXPECT_EQ(default_of("POST", "/v1/sweeps"), default_of("POST", "/v1/jobs"));
  // What a job posted without a preset runs (or its refusal, where the route has no default),
  // and which preset a model read without one answers for.
  const std::string job = default_of("POST", "/v1/jobs");
  const Response posted = call("POST", "/v1/jobs", R"({"mu_s":0.5,"mu_r":0.1,"rpm":20})");
  if (job.empty()) {
    EXPECT_GE(posted.status, 400) << posted.body;
  } else {
    ASSERT_EQ(posted.status, 202) << posted.body;
    EXPECT_EQ(json::parse(posted.body).at("preset"), job);
    const json& listed = named(list, job).at("default_for");
    EXPECT_NE(std::find(listed.begin(), listed.end(), "POST /v1/jobs"), listed.end());
  }
  const std::string model = default_of("GET", "/v1/model");
  EXPECT_EQ(json::parse(call("GET", "/v1/model").body).at("preset"), model);
  EXPECT_TRUE(named(list, "coarse").at("default_for").empty());
}

}  // namespace
}  // namespace repose::api
