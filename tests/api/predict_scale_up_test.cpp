// Issue 34 item 7: a prediction at another drum says what it rests on. Eq. 3 reads the drum only
// through Fr = sqrt(w^2 D / 2 g), so the AoR at (D, rpm) must be the model drum's at the speed
// with the same Fr, rpm sqrt(D / 0.14) (Froude similarity, computed here from the definition),
// and scale_up names that speed, the model's drum and the drum-to-particle ratios: the paper
// preset's runs have D/d50 = 0.14 m / (5 x 0.9046 mm) = 31 ("the drum size was about 30 times
// larger than the median particle diameter", the paper's section 2.3).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <utility>

#include "api/model_routes.hpp"
#include "tests/api/error_body.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

constexpr double kPaperDrumM = 0.14;
constexpr double kPaperD50M = 5.0 * 0.9046e-3;  // Table 1's d50, scaled x5 as the paper's runs

class ScaleUp : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_model_routes(router_, *context_);
  }
  json get(const std::string& target, int status = 200) {
    const Response r = call("GET", target);
    EXPECT_EQ(r.status, status) << target << " " << r.body;
    return json::parse(r.body);
  }
};

TEST_F(ScaleUp, APlantDrumIsTheModelDrumAtTheSameFroudeNumber) {
  const json plant = get("/v1/predict?mu_s=0.8&mu_r=0.35&rpm=10&drum_diameter_m=0.5");
  const double same_fr_rpm = 10.0 * std::sqrt(0.5 / kPaperDrumM);
  const json lab = get("/v1/predict?mu_s=0.8&mu_r=0.35&rpm=" + std::to_string(same_fr_rpm));
  EXPECT_NEAR(plant.at("aor_deg").get<double>(), lab.at("aor_deg").get<double>(), 1e-5);
  EXPECT_NEAR(plant.at("froude").get<double>(), lab.at("froude").get<double>(), 1e-7);
  EXPECT_TRUE(lab.at("scale_up").is_null()) << lab;  // the model's own drum: nothing scaled

  const json& s = plant.at("scale_up");
  ASSERT_TRUE(s.is_object()) << plant;
  EXPECT_EQ(s.at("basis"), "froude_similarity");
  EXPECT_EQ(s.at("extrapolated"), json::array({"drum_diameter_m"}));
  EXPECT_DOUBLE_EQ(s.at("model_drum_diameter_m").get<double>(), kPaperDrumM);
  EXPECT_NEAR(s.at("diameter_ratio").get<double>(), 0.5 / kPaperDrumM, 1e-12);
  EXPECT_NEAR(s.at("model_drum_rpm").get<double>(), same_fr_rpm, 1e-9);
  EXPECT_NEAR(s.at("model_d_over_d50").get<double>(), kPaperDrumM / kPaperD50M, 1e-9);
  EXPECT_NEAR(s.at("model_d_over_d50").get<double>(), 30.0, 1.5);  // "about 30"
  EXPECT_TRUE(s.at("d_over_d50").is_null());
  const std::string warning = s.at("warning");
  EXPECT_NE(warning.find("drum_diameter_m"), std::string::npos) << warning;
  EXPECT_NE(warning.find("Froude similarity"), std::string::npos) << warning;
  // The existing flags agree: the drum is outside the fitted domain.
  EXPECT_TRUE(plant.at("extrapolation").get<bool>());
  EXPECT_EQ(plant.at("outside_domain"), json::array({"drum_diameter_m"}));
}

TEST_F(ScaleUp, AParticleSizeComparesTheDrumToParticleRatio) {
  // The real powder (d50 0.9046 mm) in the lab drum: D/d50 155, five times the runs' 31, the
  // drum itself the model's.
  const json lab = get("/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&particle_d50_m=0.0009046");
  const json& s = lab.at("scale_up");
  ASSERT_TRUE(s.is_object()) << lab;
  EXPECT_EQ(s.at("extrapolated"), json::array({"d_over_d50"}));
  EXPECT_NEAR(s.at("d_over_d50").get<double>(), kPaperDrumM / 0.9046e-3, 1e-9);
  EXPECT_DOUBLE_EQ(s.at("diameter_ratio").get<double>(), 1.0);
  EXPECT_FALSE(lab.at("extrapolation").get<bool>());  // within the fitted domain otherwise
  // Particles scaled with the drum keep the runs' D/d50: only the drum is extrapolated.
  const double d50 = 0.5 / (kPaperDrumM / kPaperD50M);
  const json geometric = get("/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&drum_diameter_m=0.5"
                             "&particle_d50_m=" + std::to_string(d50));
  EXPECT_EQ(geometric.at("scale_up").at("extrapolated"), json::array({"drum_diameter_m"}))
      << geometric;
  // A d50 is rarely known to better than a few per cent: within 2 % of the runs' ratio is theirs.
  for (const auto& [factor, flagged] : {std::pair{1.01, false}, std::pair{0.99, false},
                                        std::pair{1.05, true}, std::pair{0.95, true}}) {
    const json p = get("/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&particle_d50_m=" +
                       std::to_string(kPaperD50M * factor));
    EXPECT_EQ(p.at("scale_up").at("extrapolated"),
              flagged ? json::array({"d_over_d50"}) : json::array())
        << factor;
  }
  // A plant drum with the real powder: both.
  const json plant = get("/v1/predict?mu_s=0.8&mu_r=0.35&rpm=10&drum_diameter_m=3"
                         "&particle_d50_m=0.0009");
  EXPECT_EQ(plant.at("scale_up").at("extrapolated"),
            json::array({"drum_diameter_m", "d_over_d50"}));
  EXPECT_NEAR(plant.at("scale_up").at("d_over_d50").get<double>(), 3.0 / 0.0009, 1e-6);
}

TEST_F(ScaleUp, ABadParticleSizeIsRefusedNamingTheField) {
  const Response r = call("GET", "/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&particle_d50_m=1");
  ASSERT_EQ(r.status, 422) << r.body;
  EXPECT_EQ(error_of(r).at("field"), "particle_d50_m");
  EXPECT_EQ(error_of(r).at("message"),
            "particle_d50_m = 1 is outside the allowed range [1e-06, 0.1]");
}

TEST_F(ScaleUp, ABatchAnswersEachPointsScaleUp) {
  const Response r = call("POST", "/v1/predict",
                          R"({"points":[{"mu_s":0.8,"mu_r":0.35,"rpm":20},)"
                          R"({"mu_s":0.8,"mu_r":0.35,"rpm":10,"drum_diameter_m":0.5},)"
                          R"({"mu_s":0.8,"mu_r":0.35,"rpm":10,"particle_d50_m":0.2}]})");
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = json::parse(r.body);
  const json& p = j.at("predictions");
  EXPECT_TRUE(p[0].at("scale_up").is_null());
  const json single = get("/v1/predict?mu_s=0.8&mu_r=0.35&rpm=10&drum_diameter_m=0.5");
  EXPECT_EQ(p[1].at("scale_up"), single.at("scale_up"));  // GET and POST write it alike
  EXPECT_EQ(p[2].at("error").at("field"), "points[2].particle_d50_m");
  EXPECT_EQ(j.at("n_failed"), 1);
}

}  // namespace
}  // namespace repose::api
