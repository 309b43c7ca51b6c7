// Table 4 of the paper against both named reference models. The two columns disagree (see
// ../shared/reference/README.md): each model is checked against its own column only.
#include "model/reference_models.hpp"

#include <gtest/gtest.h>

#include "model/predict.hpp"

namespace repose::model {
namespace {

double at_table4(const Model& m, double rpm) {
  Observation q;
  q.froude = froude_from_rpm(rpm, 0.14);
  q.mu_s = 0.8;
  q.mu_r = 0.35;
  return predict(m, q).aor_deg;
}

TEST(ReferenceModels, PaperCoefficientsGiveTheirOwnNumbers) {
  const Model m = *reference_model("paper");
  EXPECT_NEAR(at_table4(m, 5), 37.01, 0.005);
  EXPECT_NEAR(at_table4(m, 10), 38.31, 0.005);
  EXPECT_NEAR(at_table4(m, 20), 40.90, 0.005);
  EXPECT_NEAR(at_table4(m, 30), 43.49, 0.005);
}

TEST(ReferenceModels, PaperTable4ReproducesThePrintedFitColumn) {
  const Model m = *reference_model("paper-table4");
  EXPECT_NEAR(at_table4(m, 5), 36.86, 0.005);
  EXPECT_NEAR(at_table4(m, 10), 37.84, 0.005);
  EXPECT_NEAR(at_table4(m, 20), 39.79, 0.005);
  EXPECT_NEAR(at_table4(m, 30), 41.75, 0.005);
}

TEST(ReferenceModels, TheTwoDisagreeBeyondRounding) {
  EXPECT_GT(
      at_table4(*reference_model("paper"), 30) - at_table4(*reference_model("paper-table4"), 30),
      1.0);
}

TEST(ReferenceModels, CarryAnIntervalAndThePaperDomain) {
  const Model m = *reference_model("paper");
  Observation q;
  q.froude = froude_from_rpm(20, 0.14);
  q.mu_s = 0.8;
  q.mu_r = 0.35;
  const Prediction p = predict(m, q);
  EXPECT_GT(p.se_mean_deg, 0.0);
  EXPECT_LT(p.ci95_deg[0], p.aor_deg);
  EXPECT_GT(p.pi95_deg[1], p.ci95_deg[1]);
  EXPECT_FALSE(p.extrapolation);
  q.mu_s = 1.5;
  EXPECT_TRUE(predict(m, q).extrapolation);
  EXPECT_FALSE(reference_model("nonsense").has_value());
}

}  // namespace
}  // namespace repose::model
