// The diagnosis beyond one effect, on generated data of known truth: two multiplicative effects
// accepted one after the other, a hinge with its knee, and gross outliers flagged without an
// effect being claimed for them. Several sizes and seeds each; the false-discovery rate of the
// whole sequence is counted in diagnosis_fdr_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "model/diagnosis.hpp"
#include "tests/model/diagnosis_synthetic.hpp"

namespace repose::model {
namespace {

using testing::make_synthetic;
using testing::SyntheticEffect;
using testing::SyntheticSpec;

// The terms of the first `count` effects.
std::set<std::string> terms_of(const DiagnosisReport& r, std::size_t count) {
  std::set<std::string> out;
  for (std::size_t i = 0; i < std::min(count, r.effects.size()); ++i)
    out.insert(r.effects[i].candidate.term);
  return out;
}

TEST(DiagnosisSequence, TwoMultiplicativeEffectsAreBothNamed) {
  int third = 0;  // a third effect is a false one; its rate is measured in diagnosis_fdr_test
  for (std::size_t n : {60, 120}) {
    for (std::uint64_t seed : {1, 2, 3}) {
      const auto syn = make_synthetic(
          {.n = n, .seed = seed, .effect = SyntheticEffect::kTwoCovariates, .size = 0.04});
      const DiagnosisReport r = diagnose(measurements_from_columns(syn.columns), refit_baseline());
      const std::string where = "n " + std::to_string(n) + " seed " + std::to_string(seed) + ": ";
      ASSERT_GE(r.effects.size(), 2u) << where << r.verdict;
      third += r.effects.size() > 2;
      EXPECT_EQ(terms_of(r, 2), (std::set<std::string>{"linear(" + syn.truth_variables[0] + ")",
                                                       "linear(" + syn.truth_variables[1] + ")"}))
          << where << r.verdict;
      // The second step is judged with the count of both steps' tests.
      EXPECT_EQ(r.effects[1].tests_total, r.steps[0].tests + r.steps[1].tests);
      EXPECT_LT(r.effects[1].figures.cv_rmse_deg, 0.9 * r.effects[0].figures.cv_rmse_deg) << where;
      EXPECT_EQ(r.remaining.verdict, "consistent with noise") << where << r.verdict;
      // The final model predicts with every term, each true coefficient the generated one:
      // size / half-range of its column.
      ASSERT_EQ(r.after_model.form.terms.size(), r.effects.size());
      for (const auto& name : syn.truth_variables) {
        for (const auto& cr : testing::synthetic_covariates()) {
          if (name != cr.name) continue;
          const int idx = parameter_index(r.after_model.form, "k_" + name);
          ASSERT_GE(idx, 0) << name;
          EXPECT_NEAR(r.after_model.params[idx], 0.04 / (0.5 * (cr.hi - cr.lo)),
                      4.0 * r.after_model.std_errors()[idx])
              << where << name;
        }
      }
    }
  }
  EXPECT_LE(third, 1) << third << " of 6 sets with a third effect";
}

TEST(DiagnosisSequence, HingeIsFoundWithItsKnee) {
  for (std::size_t n : {60, 150}) {
    for (std::uint64_t seed : {1, 2, 3, 4}) {
      const auto syn =
          make_synthetic({.n = n, .seed = seed, .effect = SyntheticEffect::kHinge, .size = 0.08});
      const DiagnosisReport r = diagnose(measurements_from_columns(syn.columns), refit_baseline());
      const std::string where = "n " + std::to_string(n) + " seed " + std::to_string(seed) + ": ";
      // The knee lies on a grid of deciles: a large set can still show the misplacement, which a
      // later step may patch with a term in the same variable, never in another one alone.
      ASSERT_FALSE(r.effects.empty()) << where << r.verdict;
      for (const auto& later : r.effects) {
        const auto& v = later.candidate.variables;
        EXPECT_NE(std::find(v.begin(), v.end(), syn.truth_variables[0]), v.end())
            << where << r.verdict;
      }
      const auto& e = r.effects[0];
      EXPECT_EQ(e.candidate.term, "hinge(" + syn.truth_variables[0] + ")") << where << r.verdict;
      EXPECT_NEAR(e.candidate.form_term.x0, syn.knee, 0.1 * syn.knee_range) << where << r.verdict;
      EXPECT_LT(r.after.cv_rmse_deg, 0.8 * r.before.cv_rmse_deg) << where;
    }
  }
}

TEST(DiagnosisSequence, GrossOutliersAreFlaggedAndClaimNoEffect) {
  // 3 of 50 rows shifted by +-8 deg (about 23 noise sd), no effect in the data.
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    const auto syn = make_synthetic({.n = 50, .seed = seed, .gross_outliers = 3});
    const MeasurementSet set = measurements_from_columns(syn.columns);
    const DiagnosisReport r = diagnose(set, refit_baseline());
    std::vector<std::size_t> rows;
    for (const auto& o : r.outliers) rows.push_back(o.row);
    EXPECT_EQ(rows, syn.outlier_rows) << "seed " << seed << ": " << r.verdict;
    for (const auto& o : r.outliers) EXPECT_GT(std::abs(o.z), 4.0);
    EXPECT_TRUE(r.effects.empty()) << "seed " << seed << ": " << r.verdict;

    DiagnosisOptions opt;
    opt.exclude_outliers = true;
    const DiagnosisReport clean = diagnose(set, refit_baseline(), opt);
    EXPECT_EQ(clean.excluded_rows, syn.outlier_rows);
    EXPECT_EQ(clean.n, 47u);
    EXPECT_TRUE(clean.effects.empty()) << "seed " << seed << ": " << clean.verdict;
    EXPECT_EQ(clean.remaining.verdict, "consistent with noise") << clean.verdict;
    EXPECT_LT(clean.before.rmse_deg, 0.5 * r.before.rmse_deg);  // 0.35 deg noise is left
    EXPECT_EQ(clean.verdict.rfind("refit without outlier rows", 0), 0u) << clean.verdict;
  }
}

TEST(DiagnosisSequence, AnEffectCarriedByOneRowIsFragile) {
  // A null set of 30 rows but one row far out in humidity_pct and 3 deg high: on all rows a
  // humidity effect fits it, without that row nothing is left. Cross-validation alone would
  // reject it (the held-out row is predicted badly), so its guard is switched off here to reach
  // the fragility check.
  auto syn = make_synthetic({.n = 30, .seed = 7});
  auto& c = syn.columns;
  std::size_t aor = 0, hum = 0;
  for (std::size_t j = 0; j < c.numeric_names.size(); ++j) {
    if (c.numeric_names[j] == "aor_deg") aor = j;
    if (c.numeric_names[j] == "humidity_pct") hum = j;
  }
  c.numeric[hum][4] = 200.0;
  c.numeric[aor][4] += 3.0;
  DiagnosisOptions opt;
  opt.min_cv_gain = -10.0;
  const DiagnosisReport r = diagnose(measurements_from_columns(c), refit_baseline(), opt);
  EXPECT_TRUE(r.effects.empty()) << r.verdict;
  bool fragile = false;
  for (const auto& cand : r.steps.at(0).candidates)
    if (cand.fragile) {
      fragile = true;
      EXPECT_EQ(cand.influential_row, 5u) << cand.candidate.term;
      EXPECT_NE(cand.failed.find("fragile: without row 5"), std::string::npos) << cand.failed;
    }
  EXPECT_TRUE(fragile) << r.verdict;
}

}  // namespace
}  // namespace repose::model
