// Issue 31 item 4 through the service: a preset bridged from a cheaper one answers predictions
// from the cheap preset's fit corrected on its own few results, GET /v1/model says which presets
// and how many runs of each it rests on, its intervals carry the cheap fit's uncertainty, and once
// its own results fit better without the bridge the direct fit answers.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <random>

#include "api/model_routes.hpp"
#include "model/observation.hpp"
#include "service/refit/refit_loop.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

// Eq. 3 with the paper's c, d, e and a given a, b and f, shifted by `shift` degrees.
double law(double mu_s, double mu_r, double rpm, double a, double f, double shift) {
  const double fr = model::froude_from_rpm(rpm, 0.14);
  const double s2 = mu_s * mu_s;
  return a * (1 + 0.82 * fr) * (1 + f * s2 * (mu_r + 0.11) / ((s2 + 0.02) * (mu_r + 0.35))) +
         shift;
}

class ModelBridge : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_model_routes(router_, *context_);
  }
  // n results of `preset` over the study's box, drawn from law() with noise 0.1 deg.
  void store_results(const std::string& preset, int n, double f, double shift, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> mu(0.05, 1.0), rpm(5.0, 30.0);
    std::normal_distribution<double> noise(0.0, 0.1);
    std::vector<storage::ResultRecord> rows;
    for (int i = 0; i < n; ++i) {
      storage::ResultRecord r;
      r.source = "import:test";
      r.preset = preset;
      r.rpm = rpm(rng);
      r.mu_s = mu(rng);
      r.mu_r = mu(rng);
      r.aor_mean_deg = law(r.mu_s, r.mu_r, r.rpm, 19.07, f, shift) + noise(rng);
      r.aor_sd_deg = 0.1;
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

TEST_F(ModelBridge, AFewFaithfulRunsCorrectTheCheapFitAndTheModelSaysWhatItRestsOn) {
  service::RefitLoop refits(*store_, models_, 8);
  refits.set_bridges(service::parse_bridges("quick=coarse"));
  store_results("coarse", 48, 1.37, 0.0, 1);
  ASSERT_TRUE(refits.refit("coarse"));
  store_results("quick", 5, 1.37, -2.0, 2);  // below --min-fit-results: no direct fit yet
  ASSERT_TRUE(refits.refit("quick"));

  const Response m = call("GET", "/v1/model?preset=quick");
  ASSERT_EQ(m.status, 200) << m.body;
  const json model = json::parse(m.body);
  EXPECT_EQ(model.at("model"), "bridge:quick");
  const json& on = model.at("rests_on");
  ASSERT_EQ(on.size(), 2u) << on;
  EXPECT_EQ(on[0].at("preset"), "coarse");
  EXPECT_EQ(on[0].at("runs"), 48);
  EXPECT_EQ(on[0].at("role"), "shape");
  EXPECT_EQ(on[1].at("preset"), "quick");
  EXPECT_EQ(on[1].at("runs"), 5);
  EXPECT_EQ(on[1].at("role"), "correction");

  // The prediction is the faithful law, from five faithful runs.
  const Response p = call("GET", "/v1/predict?preset=quick&mu_s=0.3&mu_r=0.6&rpm=12");
  ASSERT_EQ(p.status, 200) << p.body;
  const json pj = json::parse(p.body);
  EXPECT_NEAR(pj.at("aor_deg").get<double>(), law(0.3, 0.6, 12, 19.07, 1.37, -2.0), 0.25) << pj;
  // Its interval is wider than the level's own error alone (0.1 / sqrt(5) deg): the cheap fit's
  // uncertainty is in it.
  const double half = (pj.at("ci95_deg")[1].get<double>() - pj.at("ci95_deg")[0].get<double>()) / 2;
  EXPECT_GT(half, 1.96 * 0.1 / std::sqrt(5.0) * 1.05) << pj;
}

TEST_F(ModelBridge, TheDirectFitAnswersOnceTheFaithfulRunsShowADifferentShape) {
  service::RefitLoop refits(*store_, models_, 8);
  refits.set_bridges(service::parse_bridges("quick=coarse"));
  store_results("coarse", 48, 1.37, 0.0, 3);
  ASSERT_TRUE(refits.refit("coarse"));
  // The faithful preset's friction factor is twice as strong: no level or speed correction of
  // the cheap shape matches it, eq. 3 refit to its own runs does.
  store_results("quick", 40, 2.74, 0.0, 4);
  ASSERT_TRUE(refits.refit("quick"));
  const json model = json::parse(call("GET", "/v1/model?preset=quick").body);
  EXPECT_EQ(model.at("model"), "fit:quick");
  ASSERT_EQ(model.at("rests_on").size(), 1u);
  EXPECT_EQ(model.at("rests_on")[0].at("preset"), "quick");
  EXPECT_EQ(model.at("rests_on")[0].at("runs"), 40);
  EXPECT_EQ(model.at("rests_on")[0].at("role"), "fit");
}

TEST_F(ModelBridge, WithoutAFitOfTheCheapPresetThereIsNoBridge) {
  service::RefitLoop refits(*store_, models_, 8);
  refits.set_bridges(service::parse_bridges("quick=coarse"));
  store_results("quick", 5, 1.37, -2.0, 5);
  EXPECT_FALSE(refits.refit("quick"));
  EXPECT_EQ(models_.get("quick")->version, 0);
}

TEST(ParseBridges, NamesTheBadEntry) {
  EXPECT_TRUE(service::parse_bridges("").empty());
  EXPECT_EQ(service::parse_bridges("quick=coarse,paper=quick").at("paper"), "quick");
  for (const char* bad : {"quick", "quick=quick", "quick=fast", "quick=coarse,quick=tiny"}) {
    try {
      service::parse_bridges(bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("FAITHFUL=CHEAP"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace repose::api
