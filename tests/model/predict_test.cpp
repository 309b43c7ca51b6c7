#include "model/predict.hpp"

#include <gtest/gtest.h>

#include "model/design.hpp"
#include "model/reference_models.hpp"

namespace repose::model {
namespace {

TEST(Predict, DeltaMethodMatchesAHandComputedGradient) {
  const Model m = *reference_model("paper");
  Observation q;
  q.froude = 0.1;
  q.mu_s = 0.5;
  q.mu_r = 0.5;
  Eigen::VectorXd g(6);
  evaluate(m.form, std::span<const double>(m.params.data(), 6), q, std::span<double>(g.data(), 6));
  const double se = std::sqrt(g.dot(m.covariance * g));
  const Prediction p = predict(m, q);
  EXPECT_NEAR(p.se_mean_deg, se, 1e-12);
  EXPECT_NEAR(p.ci95_deg[1] - p.aor_deg, kZ95 * se, 1e-12);
  EXPECT_NEAR(p.pi95_deg[1] - p.aor_deg, kZ95 * std::hypot(se, kPaperNoiseSdDeg), 1e-12);
}

TEST(Predict, BatchEqualsSingle) {
  const Model m = *reference_model("paper-table4");
  const auto queries = sobol_design(100);
  std::vector<Prediction> out(queries.size());
  predict_batch(m, queries, out);
  for (std::size_t i = 0; i < queries.size(); ++i)
    EXPECT_EQ(out[i].aor_deg, predict(m, queries[i]).aor_deg);
  std::vector<Prediction> wrong(3);
  EXPECT_THROW(predict_batch(m, queries, wrong), std::invalid_argument);
}

TEST(Predict, ExtrapolationFlagFollowsTheDomain) {
  const Model m = *reference_model("paper");
  Observation q;
  q.mu_s = 0.5;
  q.mu_r = 0.5;
  q.froude = froude_from_rpm(20, 0.14);
  EXPECT_FALSE(predict(m, q).extrapolation);
  q.froude = froude_from_rpm(40, 0.14);
  EXPECT_TRUE(predict(m, q).extrapolation);
  q.froude = froude_from_rpm(20, 0.14);
  q.mu_r = 0.01;
  EXPECT_TRUE(predict(m, q).extrapolation);
}

}  // namespace
}  // namespace repose::model
