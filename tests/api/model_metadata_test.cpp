// Issue 34 item 6: what GET /v1/model and GET /v1/model/versions say about a version agrees (n,
// chi2_dof, fitted_at and the preset it was fitted for), and /v1/model names the preset asked
// for and says which model serves it.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/model_routes.hpp"
#include "model/model_json.hpp"
#include "model/reference_models.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

class ModelMetadata : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_model_routes(router_, *context_);
  }
  json get(const std::string& target) {
    const Response r = call("GET", target);
    EXPECT_EQ(r.status, 200) << target << " " << r.body;
    return json::parse(r.body);
  }
};

TEST_F(ModelMetadata, VersionZeroIsDescribedAlikeByBothRoutes) {
  const json model = get("/v1/model");
  const json zero = get("/v1/model/versions").at("versions").at(0);
  ASSERT_EQ(zero.at("version"), 0);
  ASSERT_EQ(model.at("version"), 0);
  // /v1/model said n 1600 and /v1/model/versions null: the same facts now.
  EXPECT_EQ(model.at("n"), 1600);
  for (const char* key : {"n", "chi2_dof", "fitted_at", "form", "model", "reference"}) {
    const json in_model = std::string(key) == "form" ? model["form"]["name"] : model.at(key);
    EXPECT_EQ(in_model, zero.at(key)) << key;
  }
  // Fitted for no preset: the paper reference model serves every preset without a fit.
  EXPECT_TRUE(zero.at("preset").is_null());
  EXPECT_TRUE(model.at("fitted_preset").is_null());
  EXPECT_TRUE(model.at("reference").get<bool>());
}

TEST_F(ModelMetadata, TheModelOfAPresetNamesThatPresetAndWhatServesIt) {
  // preset=tiny answered "preset": "paper".
  const json tiny = get("/v1/model?preset=tiny");
  EXPECT_EQ(tiny.at("preset"), "tiny");
  EXPECT_EQ(tiny.at("version"), 0);
  EXPECT_FALSE(tiny.contains("requested_preset"));  // one key for the preset asked for
  const std::string served = tiny.at("served_by");
  EXPECT_NE(served.find("reference model"), std::string::npos) << served;
  EXPECT_NE(served.find("preset tiny"), std::string::npos) << served;
  // Its predictions say the same preset and why they extrapolate: the 8 cm tiny drum lies outside
  // the 14 cm drum the paper model was made for.
  const json p = get("/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&preset=tiny");
  EXPECT_EQ(p.at("preset"), "tiny");
  EXPECT_TRUE(p.at("extrapolation").get<bool>());
  EXPECT_EQ(p.at("outside_domain"), json::array({"drum_diameter_m"}));
  EXPECT_EQ(get("/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20&preset=tiny&drum_diameter_m=0.14")
                .at("outside_domain"),
            json::array());
}

TEST_F(ModelMetadata, AFitIsDescribedAlikeByBothRoutes) {
  model::Model m = *model::reference_model("paper");
  m.params[0] = 21.0;
  m.stats.n = 12;
  m.stats.chi2_dof = 1.5;
  const json doc = model::model_to_json(m);
  storage::ModelVersionRecord v;
  v.preset = "quick";
  v.form = m.form.name;
  v.coefficients_json = doc.at("coefficients").dump();
  v.covariance_json = doc.at("covariance").dump();
  v.stderr_json = doc.at("stderr").dump();
  v.chi2_dof = 1.5;
  v.n = 12;
  v.domain_json = doc.at("domain").dump();
  v.model_json = doc.dump();
  const auto id = store_->model_versions().insert(v).id;
  models_.install(service::active_from_record(*store_->model_versions().get(id)));
  const json model = get("/v1/model?preset=quick");
  const json versions = get("/v1/model/versions?preset=quick").at("versions");
  ASSERT_EQ(versions.size(), 2u);
  const json& fit = versions[1];
  EXPECT_EQ(model.at("version"), id);
  EXPECT_EQ(model.at("preset"), "quick");
  EXPECT_EQ(model.at("fitted_preset"), "quick");
  EXPECT_FALSE(model.at("reference").get<bool>());
  for (const char* key : {"n", "chi2_dof", "fitted_at", "model", "reference"})
    EXPECT_EQ(model.at(key), fit.at(key)) << key;
  EXPECT_EQ(fit.at("preset"), "quick");
  // Pinned to version 0 for quick: the preset asked for, served by the reference model.
  const json pinned = get("/v1/model?preset=quick&model_version=0");
  EXPECT_EQ(pinned.at("preset"), "quick");
  EXPECT_EQ(pinned.at("version"), 0);
  EXPECT_NE(pinned.at("served_by").get<std::string>().find("pins"), std::string::npos);
}

}  // namespace
}  // namespace repose::api
