// The closed-loop diagnosis on data whose effect no column announces: a covariate effect among
// unrelated columns, a nonlinearity in speed, compound effects of two covariates, and null sets.
// Seeds and sizes vary so the tests check the method, not one data set; the false-discovery
// rate on null sets is counted over many seeds in diagnosis_fdr_test.cpp. The Table 4 check uses
// the printed numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "model/diagnosis.hpp"
#include "model/reference_models.hpp"
#include "tests/model/diagnosis_synthetic.hpp"

namespace repose::model {
namespace {

using testing::make_synthetic;
using testing::SyntheticEffect;
using testing::SyntheticSpec;

DiagnosisReport run(const SyntheticSpec& spec, std::vector<std::string>* truth = nullptr) {
  const auto syn = make_synthetic(spec);
  if (truth) *truth = syn.truth_variables;
  return diagnose(measurements_from_columns(syn.columns), refit_baseline());
}

std::set<std::string> accepted_variables(const DiagnosisReport& r) {
  if (r.effects.empty()) return {};
  const auto& v = r.effects[0].candidate.variables;
  return {v.begin(), v.end()};
}

TEST(Diagnosis, FindsACovariateEffectAmongUnrelatedColumns) {
  int linear = 0, sets = 0;
  for (std::size_t n : {16, 30, 90}) {
    for (std::uint64_t seed : {1, 2, 3, 4, 5, 6}) {
      SyntheticSpec spec{.n = n, .seed = seed, .effect = SyntheticEffect::kCovariate};
      std::vector<std::string> truth;
      const DiagnosisReport r = run(spec, &truth);
      ++sets;
      ASSERT_EQ(r.effects.size(), 1u) << "n " << n << " seed " << seed << ": " << r.verdict;
      EXPECT_EQ(accepted_variables(r), std::set<std::string>(truth.begin(), truth.end()))
          << "n " << n << " seed " << seed << ": " << r.verdict;
      EXPECT_LT(r.after.cv_rmse_deg, 0.75 * r.before.cv_rmse_deg) << r.verdict;
      // A small set may happen to be flat at one end, so a hinge can describe it better; else
      // the effect's coefficient is the generated one: size / half-range of the column.
      const auto& c = r.effects[0];
      if (c.candidate.term != "linear(" + truth[0] + ")") continue;
      ++linear;
      const auto& cov = testing::synthetic_covariates()[seed % 6];
      EXPECT_NEAR(c.value, 0.04 / (0.5 * (cov.hi - cov.lo)), 4.0 * c.stderr_value) << r.verdict;
    }
  }
  EXPECT_GE(linear, sets - 2) << linear << " of " << sets << " found as linear";
}

TEST(Diagnosis, FindsANonlinearityInSpeed) {
  for (std::size_t n : {40, 120}) {
    for (std::uint64_t seed : {11, 12, 13, 14}) {
      SyntheticSpec spec{
          .n = n, .seed = seed, .effect = SyntheticEffect::kSpeedSquare, .size = 0.20};
      const DiagnosisReport r = run(spec);
      ASSERT_EQ(r.effects.size(), 1u) << "n " << n << " seed " << seed << ": " << r.verdict;
      EXPECT_EQ(r.effects[0].candidate.term, "square(froude)") << r.verdict;
      EXPECT_EQ(accepted_variables(r), std::set<std::string>{"froude"});
      EXPECT_LT(r.after.cv_rmse_deg, 0.9 * r.before.cv_rmse_deg) << r.verdict;
    }
  }
}

TEST(Diagnosis, FindsACompoundProductOfTwoCovariates) {
  for (std::size_t n : {40, 100}) {
    for (std::uint64_t seed : {21, 22, 23, 24}) {
      SyntheticSpec spec{.n = n, .seed = seed, .effect = SyntheticEffect::kProduct, .size = 0.04};
      std::vector<std::string> truth;
      const DiagnosisReport r = run(spec, &truth);
      ASSERT_EQ(r.effects.size(), 1u) << "n " << n << " seed " << seed << ": " << r.verdict;
      EXPECT_EQ(accepted_variables(r), std::set<std::string>(truth.begin(), truth.end()))
          << "n " << n << " seed " << seed << ": " << r.verdict;
      EXPECT_EQ(r.effects[0].candidate.term.rfind("product(", 0), 0u) << r.verdict;
      EXPECT_LT(r.after.cv_rmse_deg, 0.75 * r.before.cv_rmse_deg) << r.verdict;
    }
  }
}

TEST(Diagnosis, FindsACompoundRatioOfTwoCovariates) {
  for (std::uint64_t seed : {31, 32, 33}) {
    SyntheticSpec spec{.n = 60, .seed = seed, .effect = SyntheticEffect::kRatio, .size = 0.03};
    std::vector<std::string> truth;
    const DiagnosisReport r = run(spec, &truth);
    ASSERT_EQ(r.effects.size(), 1u) << "seed " << seed << ": " << r.verdict;
    EXPECT_EQ(r.effects[0].candidate.term, "ratio(" + truth[0] + "," + truth[1] + ")") << r.verdict;
    EXPECT_LT(r.after.cv_rmse_deg, 0.8 * r.before.cv_rmse_deg) << r.verdict;
  }
}

TEST(Diagnosis, NullSetsYieldNoEffect) {
  for (std::size_t n : {6, 12, 30, 80}) {
    for (std::uint64_t seed : {41, 42, 43, 44, 45}) {
      const DiagnosisReport r = run({.n = n, .seed = seed});
      EXPECT_TRUE(r.effects.empty()) << "n " << n << " seed " << seed << ": " << r.verdict;
      EXPECT_EQ(r.after.cv_rmse_deg, r.before.cv_rmse_deg);
      EXPECT_FALSE(r.steps.at(0).candidates.empty());
      EXPECT_EQ(r.remaining.verdict, "consistent with noise") << r.verdict;
    }
  }
}

TEST(Diagnosis, NullSetsWithMisstatedErrorsYieldNoEffect) {
  // The stated aor_sd_deg is half the true scatter, or absent: the F test does not rely on it.
  for (std::uint64_t seed : {51, 52, 53, 54, 55, 56}) {
    EXPECT_TRUE(run({.n = 35, .seed = seed, .stated_sd_factor = 0.5}).effects.empty()) << seed;
    EXPECT_TRUE(run({.n = 35, .seed = seed, .with_sd_column = false}).effects.empty()) << seed;
  }
}

TEST(Diagnosis, FixedBaselineFindsCovariateAndNothingOnNull) {
  const Model table4 = *reference_model("paper-table4");
  for (std::uint64_t seed : {61, 62, 63}) {
    auto syn = make_synthetic({.n = 30, .seed = seed, .effect = SyntheticEffect::kCovariate});
    const DiagnosisReport hit =
        diagnose(measurements_from_columns(syn.columns), fixed_baseline(table4));
    // The generated factor is centred on the column's range, not on the data's mean, which a
    // fixed baseline has no free level to absorb: a later step may take that level up.
    ASSERT_FALSE(hit.effects.empty()) << hit.verdict;
    EXPECT_EQ(accepted_variables(hit),
              std::set<std::string>(syn.truth_variables.begin(), syn.truth_variables.end()));
    EXPECT_TRUE(hit.baseline_free.empty());
    syn = make_synthetic({.n = 30, .seed = seed});
    const DiagnosisReport null =
        diagnose(measurements_from_columns(syn.columns), fixed_baseline(table4));
    EXPECT_TRUE(null.effects.empty()) << null.verdict;
  }
}

TEST(Diagnosis, FixedBaselineFindsACompoundThatAveragesOut) {
  // A fixed baseline has no free level: an uncentred 1 + k x y would also shift the level, so
  // the compound must be centred on the data to describe an effect that averages out.
  const Model table4 = *reference_model("paper-table4");
  for (std::uint64_t seed : {31, 32, 33}) {
    const auto syn =
        make_synthetic({.n = 60, .seed = seed, .effect = SyntheticEffect::kProduct, .size = 0.04});
    const DiagnosisReport r =
        diagnose(measurements_from_columns(syn.columns), fixed_baseline(table4));
    // As above, a later step may take up the level the generated factor leaves.
    ASSERT_FALSE(r.effects.empty()) << "seed " << seed << ": " << r.verdict;
    EXPECT_EQ(accepted_variables(r),
              std::set<std::string>(syn.truth_variables.begin(), syn.truth_variables.end()))
        << "seed " << seed << ": " << r.verdict;
    EXPECT_LT(r.effects[0].figures.cv_rmse_deg, 0.75 * r.before.cv_rmse_deg) << r.verdict;
  }
}

TEST(Diagnosis, FixedPaperBaselineOnTable4DataNeedsAFlatterSpeedSlope) {
  // Data exactly on the Table 4 fit column, 35.88 (1 + 0.616 Fr), with small noise, against the
  // printed coefficients (b = 0.82): the slope correction is the effect and b falls to ~0.62.
  auto syn = make_synthetic({.n = 40, .seed = 71, .noise_sd_deg = 0.1});
  const DiagnosisReport r =
      diagnose(measurements_from_columns(syn.columns), fixed_baseline(*reference_model("paper")));
  ASSERT_EQ(r.effects.size(), 1u) << r.verdict;
  const auto& c = r.effects[0];
  EXPECT_EQ(c.candidate.term, "slope(froude)") << r.verdict;
  EXPECT_NEAR(c.value, 0.616, 0.05);
}

MeasurementColumns table4_columns() {
  // ../shared/reference/table4_measured.csv
  MeasurementColumns c;
  c.numeric_names = {"rpm",           "mu_s",         "mu_r",
                     "aor_deg",       "aor_sd_deg",   "drum_diameter_m",
                     "drum_length_m", "fill_fraction"};
  c.numeric = {{5, 10, 20, 30},          {0.8, 0.8, 0.8, 0.8},
               {0.35, 0.35, 0.35, 0.35}, {37.25, 37.94, 40.28, 42.71},
               {0.33, 1.40, 0.67, 0.91}, {0.14, 0.14, 0.14, 0.14},
               {0.18, 0.18, 0.18, 0.18}, {0.40, 0.40, 0.40, 0.40}};
  c.label_names = {"source"};
  c.labels = {{"experiment", "experiment", "experiment", "experiment"}};
  return c;
}

TEST(Diagnosis, Table4AgainstTheFitColumnHasChiSquareAboutThree) {
  const MeasurementSet set = measurements_from_columns(table4_columns());
  const DiagnosisReport r = diagnose(set, fixed_baseline(*reference_model("paper-table4")));
  // Independent arithmetic from the printed columns of Table 4.
  const double exp[4] = {37.25, 37.94, 40.28, 42.71}, sd[4] = {0.33, 1.4, 0.67, 0.91};
  const double fit[4] = {36.86, 37.84, 39.79, 41.75};
  double chi2 = 0.0;
  for (int i = 0; i < 4; ++i) chi2 += std::pow((exp[i] - fit[i]) / sd[i], 2);
  EXPECT_NEAR(r.before.chi2, chi2, 0.05);
  EXPECT_NEAR(chi2, 3.05, 0.05);
  ASSERT_TRUE(r.before.chi2_dof);
  EXPECT_NEAR(*r.before.chi2_dof, chi2 / 4.0, 0.02);
  EXPECT_GT(*r.before.chi2_p_value, 0.5);  // no sign of a missing effect at all
  EXPECT_TRUE(r.effects.empty()) << r.verdict;
  // The constant plant columns cannot carry an effect and are said to be skipped.
  EXPECT_NE(std::find(r.skipped_constant.begin(), r.skipped_constant.end(), "drum_length_m"),
            r.skipped_constant.end());
  EXPECT_TRUE(diagnose(set, refit_baseline()).effects.empty());
}

TEST(Diagnosis, TooFewRowsIsAClearError) {
  MeasurementColumns c = table4_columns();
  for (auto& col : c.numeric) col.resize(3);
  c.labels[0].resize(3);
  const MeasurementSet set = measurements_from_columns(c);
  try {
    diagnose(set, refit_baseline());
    FAIL() << "3 rows accepted";
  } catch (const MeasurementError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 4"), std::string::npos) << e.what();
  }
}

TEST(Diagnosis, NamingAConstantCovariateIsAClearError) {
  const MeasurementSet set = measurements_from_columns(table4_columns());
  DiagnosisOptions opt;
  opt.candidates.only_covariates = {"fill_fraction"};
  try {
    diagnose(set, refit_baseline(), opt);
    FAIL() << "constant covariate accepted";
  } catch (const MeasurementError& e) {
    EXPECT_NE(std::string(e.what()).find("'fill_fraction' is constant"), std::string::npos)
        << e.what();
  }
  opt.candidates.only_covariates = {"humidity"};
  EXPECT_THROW(diagnose(set, refit_baseline(), opt), MeasurementError);
}

}  // namespace
}  // namespace repose::model
