// Carrying a closed-loop extension with several terms onto a new fit of the base form: every
// term and its coefficient survives, the base parameters are the new fit's, and predictions
// multiply the new base by every term's factor.
#include "model/extension.hpp"

#include <gtest/gtest.h>

#include "model/reference_models.hpp"

namespace repose::model {
namespace {

Model two_term_extension() {
  Model m = *reference_model("paper");
  m.name = "refit+linear(humidity_pct)+hinge(fill_fraction)";
  m.form.terms.push_back({"k_humidity_pct", TermKind::kLinear, "humidity_pct", 50.0, "", 0.0});
  m.form.terms.push_back(
      {"k_fill_fraction_hinge", TermKind::kHinge, "fill_fraction", 0.35, "", 0.0});
  m.params.conservativeResize(8);
  m.params[6] = 0.001;
  m.params[7] = 0.4;
  m.covariance = Eigen::MatrixXd::Identity(8, 8) * 1e-6;
  m.domain.covariates["humidity_pct"] = {20.0, 80.0};
  m.domain.covariates["fill_fraction"] = {0.25, 0.5};
  return m;
}

TEST(Extension, CarriesEveryTermOntoTheNewBase) {
  const Model extended = two_term_extension();
  Model base = *reference_model("paper");
  base.params[0] = 21.0;  // a new fit moved the level and the slope
  base.params[1] = 0.7;
  const Model out = carry_extension(base, extended);
  ASSERT_EQ(out.form.terms.size(), 2u);
  EXPECT_DOUBLE_EQ(out.param("a"), 21.0);
  EXPECT_DOUBLE_EQ(out.param("b"), 0.7);
  EXPECT_DOUBLE_EQ(out.param("k_humidity_pct"), 0.001);
  EXPECT_DOUBLE_EQ(out.param("k_fill_fraction_hinge"), 0.4);
  EXPECT_DOUBLE_EQ(out.covariance(7, 7), 1e-6);
  EXPECT_EQ(out.domain.covariates.count("fill_fraction"), 1u);

  Observation o;
  o.froude = 0.2;
  o.mu_s = 0.8;
  o.mu_r = 0.35;
  o.covariates["humidity_pct"] = 60.0;
  o.covariates["fill_fraction"] = 0.45;
  const double new_base = evaluate(base.form, {base.params.data(), 6}, o);
  const double want = new_base * (1 + 0.001 * (60.0 - 50.0)) * (1 + 0.4 * (0.45 - 0.35));
  EXPECT_NEAR(evaluate(out.form, {out.params.data(), 8}, o), want, 1e-12);
}

}  // namespace
}  // namespace repose::model
