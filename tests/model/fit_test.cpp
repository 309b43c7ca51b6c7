#include "model/fit.hpp"

#include <gtest/gtest.h>

#include "model/design.hpp"
#include "model/model_json.hpp"
#include "model/predict.hpp"
#include "model/reference_models.hpp"
#include "synthetic.hpp"

namespace repose::model {
namespace {

using testing::synthesize;

TEST(Fit, RecoversKnownCoefficientsWithinThreeStandardErrors) {
  const Eigen::VectorXd truth = paper_coefficients();
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto data = synthesize(base_form(), truth, paper_grid(), kPaperNoiseSdDeg, seed);
    FitOptions opt;
    opt.start = Eigen::VectorXd(6);
    *opt.start << 25.0, 0.5, 0.2, 0.5, 0.05, 1.0;  // deliberately away from the truth
    const Model m = fit(base_form(), data, opt);
    ASSERT_TRUE(m.stats.converged) << m.stats.message;
    EXPECT_FALSE(m.stats.regularised);
    EXPECT_EQ(m.stats.n, 1600u);
    EXPECT_EQ(m.stats.dof, 1594);
    EXPECT_NEAR(m.stats.chi2_dof, 1.0, 0.12);  // chi2/dof of 1594 dof: sd 0.035
    EXPECT_NEAR(m.stats.rmse_deg, kPaperNoiseSdDeg, 0.03);
    const Eigen::VectorXd se = m.std_errors();
    for (int i = 0; i < 6; ++i) {
      EXPECT_GT(se[i], 0.0);
      EXPECT_LT(std::abs(m.params[i] - truth[i]), 3 * se[i]) << "param " << i << " seed " << seed;
    }
    EXPECT_NEAR(m.domain.mu_s.lo, 0.05, 1e-12);
    EXPECT_NEAR(m.domain.mu_s.hi, 1.0, 1e-12);
    EXPECT_NEAR(m.domain.froude.hi, froude_from_rpm(30, 0.14), 1e-12);
  }
}

TEST(Fit, IntervalsCoverTheTruthAboutNinetyFivePercent) {
  const Eigen::VectorXd truth = paper_coefficients();
  const std::span<const double> tp(truth.data(), 6);
  const auto design = sobol_design(60);
  const auto queries = latin_hypercube(2, DesignBox{}, 99);
  int ci_hits = 0, pi_hits = 0, trials = 0;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, kPaperNoiseSdDeg);
  for (unsigned seed = 1; seed <= 300; ++seed) {
    const Model m =
        fit(base_form(), synthesize(base_form(), truth, design, kPaperNoiseSdDeg, seed));
    ASSERT_FALSE(m.stats.regularised);
    for (const Observation& q : queries) {
      const double mean = evaluate(base_form(), tp, q);
      const Prediction p = predict(m, q);
      ci_hits += p.ci95_deg[0] <= mean && mean <= p.ci95_deg[1];
      const double fresh = mean + noise(rng);
      pi_hits += p.pi95_deg[0] <= fresh && fresh <= p.pi95_deg[1];
      ++trials;
    }
  }
  const double ci = static_cast<double>(ci_hits) / trials;
  const double pi = static_cast<double>(pi_hits) / trials;
  // 600 trials: binomial sd about 0.009 around 0.95.
  EXPECT_GT(ci, 0.92);
  EXPECT_LT(ci, 0.985);
  EXPECT_GT(pi, 0.92);
  EXPECT_LT(pi, 0.985);
}

TEST(Fit, FixedParametersStayAndHaveNoVariance) {
  const Eigen::VectorXd truth = paper_coefficients();
  const auto data = synthesize(base_form(), truth, sobol_design(40), 0.3, 5);
  FitOptions opt;
  opt.fixed = {"c", "d", "e", "f"};
  const Model m = fit(base_form(), data, opt);
  for (int i = 2; i < 6; ++i) {
    EXPECT_EQ(m.params[i], truth[i]);
    EXPECT_EQ(m.covariance(i, i), 0.0);
    EXPECT_TRUE(m.fixed[static_cast<std::size_t>(i)]);
  }
  EXPECT_EQ(m.stats.dof, 38);
  EXPECT_GT(m.std_errors()[0], 0.0);
}

TEST(Fit, FourPointsAtOneFrictionAreRegularisedAndSayWhy) {
  // The paper's four experiments, all at mu_s = 0.8, mu_r = 0.35.
  std::vector<Observation> data;
  const double rpm[] = {5, 10, 20, 30}, aor[] = {37.25, 37.94, 40.28, 42.71},
               sd[] = {0.33, 1.40, 0.67, 0.91};
  for (int i = 0; i < 4; ++i) {
    Observation o;
    o.froude = froude_from_rpm(rpm[i], 0.14);
    o.mu_s = 0.8;
    o.mu_r = 0.35;
    o.aor_deg = aor[i];
    o.sd_deg = sd[i];
    data.push_back(o);
  }
  const Model m = fit(base_form(), data);
  EXPECT_TRUE(m.stats.regularised);
  EXPECT_EQ(m.stats.prior, "paper");
  EXPECT_NE(m.stats.message.find("regularised"), std::string::npos);
  EXPECT_TRUE(m.std_errors().allFinite());
  EXPECT_TRUE(std::isnan(m.stats.chi2_dof));  // 4 points, 6 free parameters

  FitOptions never;
  never.prior_mode = PriorMode::kNever;
  const Model raw = fit(base_form(), data, never);
  EXPECT_FALSE(raw.stats.regularised);
  EXPECT_NE(raw.stats.message.find("unreliable"), std::string::npos);
}

TEST(Fit, NewTermAloneOrTogetherWithTheBase) {
  Form f = base_form();
  f.terms.push_back({"k_len", TermKind::kLinear, "drum_length_m", 0.18, "", 0.0});
  Eigen::VectorXd truth(7);
  truth << 19.07, 0.82, 0.11, 0.35, 0.02, 1.37, 0.8;
  std::vector<Observation> design;
  int i = 0;
  for (Observation o : sobol_design(400)) {
    o.covariates["drum_length_m"] = 0.12 + 0.03 * (i++ % 5);
    design.push_back(o);
  }
  const auto data = synthesize(f, truth, design, 0.3, 11);
  FitOptions only_k;
  only_k.start = default_start(f);
  only_k.fixed = {"a", "b", "c", "d", "e", "f"};
  const Model mk = fit(f, data, only_k);
  EXPECT_LT(std::abs(mk.param("k_len") - 0.8), 3 * mk.std_errors()[6]);
  EXPECT_EQ(mk.stats.dof, 399);
  EXPECT_TRUE(mk.domain.covariates.count("drum_length_m"));

  const Model all = fit(f, data);
  const Eigen::VectorXd se = all.std_errors();
  for (int p = 0; p < 7; ++p) EXPECT_LT(std::abs(all.params[p] - truth[p]), 3 * se[p]) << p;
}

TEST(Fit, WithoutSdUsesUnitWeightsAndTheScatter) {
  auto data = synthesize(base_form(), paper_coefficients(), paper_grid(), 0.5, 3);
  for (auto& o : data) o.sd_deg = 1.0;
  FitOptions opt;
  opt.sd_known = false;
  const Model m = fit(base_form(), data, opt);
  EXPECT_FALSE(m.stats.weighted);
  EXPECT_TRUE(m.stats.stderr_scaled);
  EXPECT_NEAR(m.stats.chi2_dof, 0.25, 0.03);  // residual variance 0.5^2 with unit weights
  EXPECT_NEAR(m.residual_sd_deg, 0.5, 0.03);
}

TEST(Fit, ScalesStderrWhenTheScatterExceedsTheStatedSd) {
  auto data = synthesize(base_form(), paper_coefficients(), paper_grid(), 0.6, 4);
  for (auto& o : data) o.sd_deg = 0.3;  // claims half the real noise
  const Model scaled = fit(base_form(), data);
  EXPECT_TRUE(scaled.stats.stderr_scaled);
  EXPECT_NEAR(scaled.stats.chi2_dof, 4.0, 0.4);
  FitOptions opt;
  opt.scale_stderr = false;
  const Model raw = fit(base_form(), data, opt);
  EXPECT_FALSE(raw.stats.stderr_scaled);
  EXPECT_NEAR(scaled.std_errors()[0] / raw.std_errors()[0], std::sqrt(scaled.stats.chi2_dof), 1e-6);
}

TEST(Fit, RejectsBadInput) {
  EXPECT_THROW(fit(base_form(), {}), std::invalid_argument);
  auto data = synthesize(base_form(), paper_coefficients(), sobol_design(20), 0.3, 1);
  data[3].sd_deg = 0.0;
  EXPECT_THROW(fit(base_form(), data), std::invalid_argument);
  data[3].sd_deg = 0.3;
  data[4].aor_deg = std::nan("");
  EXPECT_THROW(fit(base_form(), data), std::invalid_argument);
  data[4].aor_deg = 40;
  FitOptions opt;
  opt.fixed = {"z"};
  EXPECT_THROW(fit(base_form(), data, opt), std::invalid_argument);
}

TEST(Fit, ModelJsonRoundTripPredictsTheSame) {
  const auto data = synthesize(base_form(), paper_coefficients(), sobol_design(64), 0.3, 8);
  const Model m = fit(base_form(), data);
  const Model back = model_from_json(nlohmann::json::parse(model_to_json(m).dump()));
  Observation q;
  q.froude = 0.12;
  q.mu_s = 0.4;
  q.mu_r = 0.6;
  const Prediction a = predict(m, q), b = predict(back, q);
  EXPECT_NEAR(a.aor_deg, b.aor_deg, 1e-9);
  EXPECT_NEAR(a.se_mean_deg, b.se_mean_deg, 1e-9);
  EXPECT_EQ(back.stats.n, 64u);
  EXPECT_NEAR(back.stats.chi2_dof, m.stats.chi2_dof, 1e-12);
}

}  // namespace
}  // namespace repose::model
