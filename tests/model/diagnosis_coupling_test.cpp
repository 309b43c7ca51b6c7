// Issue 32: candidate terms in how the model's own inputs act (the speed slope as a function of
// mu_s or mu_r, the friction factor's strength as a function of Fr). The new term kinds against
// hand-written formulas and finite differences, the candidates a study-shaped set gets, and the
// diagnosis on generated study-shaped sets of known truth (tests/model/coupling_synthetic.hpp):
// a coupling through mu_s, one through mu_r, and none (eq. 3 itself). The false-effect rate over
// hundreds of null sets is bench/diagnosis_coupling.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "model/coupling.hpp"
#include "model/diagnosis.hpp"
#include "model/model_json.hpp"
#include "model/reference_models.hpp"
#include "tests/model/coupling_synthetic.hpp"

namespace repose::model {
namespace {

using testing::Coupling;
using testing::make_study_set;

Observation at(double fr, double mu_s, double mu_r) {
  Observation o;
  o.froude = fr;
  o.mu_s = mu_s;
  o.mu_r = mu_r;
  return o;
}

double paper_value(const Form& f, std::vector<double> extra, const Observation& o) {
  std::vector<double> p = {19.07, 0.82, 0.11, 0.35, 0.02, 1.37};
  p.insert(p.end(), extra.begin(), extra.end());
  return evaluate(f, p, o);
}

TEST(Coupling, FrictionSlopeScalesTheFrictionFactorsStrength) {
  // f -> f (1 + k (Fr - x0)) in eq. 3, written out by hand.
  Form f = base_form();
  f.terms.push_back({"k", TermKind::kFrictionSlope, "froude", 0.15, "", 0.0, 0.0});
  const Observation o = at(0.25, 0.3, 0.6);
  const double s2 = 0.09, k = -2.0;
  const double fk = 1.37 * (1.0 + k * (0.25 - 0.15));
  const double want =
      19.07 * (1 + 0.82 * 0.25) * (1 + fk * s2 * (0.6 + 0.11) / ((s2 + 0.02) * 0.95));
  EXPECT_NEAR(paper_value(f, {k}, o), want, 1e-10);
  EXPECT_FALSE(speed_separable(f));
}

TEST(Coupling, HingeProductsAndShiftedRatioByHand) {
  Form f = base_form();
  f.terms.push_back({"k1", TermKind::kHingeBelowProduct, "mu_s", 0.2, "froude", 0.1, 0.0});
  f.terms.push_back({"k2", TermKind::kHingeProduct, "mu_r", 0.4, "froude", 0.1, 0.01});
  f.terms.push_back({"k3", TermKind::kRatio, "froude", 0.0, "mu_s", -0.1, 0.5});
  const Observation o = at(0.2, 0.05, 0.7);
  const double base = paper_value(base_form(), {}, o);
  const double want = base * (1 + 0.5 * (0.2 - 0.05) * (0.2 - 0.1)) *
                      (1 - 1.0 * ((0.7 - 0.4) * (0.2 - 0.1) - 0.01)) *
                      (1 + 0.3 * (0.2 / (0.05 + 0.1) - 0.5));
  EXPECT_NEAR(paper_value(f, {0.5, -1.0, 0.3}, o), want, 1e-10);
  // Above its knee the mirror hinge is inactive.
  EXPECT_NEAR(paper_value(f, {0.5, 0.0, 0.0}, at(0.2, 0.5, 0.7)),
              paper_value(base_form(), {}, at(0.2, 0.5, 0.7)), 1e-12);
  EXPECT_FALSE(speed_separable(f));
}

TEST(Coupling, AnalyticGradientMatchesFiniteDifferences) {
  Form f = base_form();
  f.terms.push_back({"k1", TermKind::kFrictionSlope, "froude", 0.15, "", 0.0, 0.0});
  f.terms.push_back({"k2", TermKind::kHingeBelowProduct, "mu_s", 0.4, "froude", 0.1, 0.0});
  f.terms.push_back({"k3", TermKind::kRatio, "froude", 0.0, "mu_s", -0.1, 0.5});
  f.terms.push_back({"k4", TermKind::kFrictionSlope, "froude", 0.0, "", 0.0, 0.0});
  std::vector<double> p = {19.07, 0.82, 0.11, 0.35, 0.02, 1.37, -1.5, 0.7, 0.2, 0.4};
  std::vector<double> g(p.size());
  const Observation o = at(0.21, 0.3, 0.45);
  evaluate(f, p, o, g);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(p[i]));
    auto q = p;
    q[i] += h;
    const double up = evaluate(f, q, o);
    q[i] -= 2 * h;
    const double down = evaluate(f, q, o);
    EXPECT_NEAR(g[i], (up - down) / (2 * h), 1e-5 * std::max(1.0, std::abs(g[i]))) << "param " << i;
  }
}

TEST(Coupling, NewKindsSurviveTheJsonRoundTrip) {
  Form f = base_form();
  f.terms.push_back({"k1", TermKind::kFrictionSlope, "froude", 0.15, "", 0.0, 0.0});
  f.terms.push_back({"k2", TermKind::kHingeProduct, "mu_r", 0.4, "froude", 0.1, 0.01});
  f.terms.push_back({"k3", TermKind::kHingeBelowProduct, "mu_s", 0.2, "froude", 0.1, 0.0});
  f.terms.push_back({"k4", TermKind::kRatio, "froude", 0.0, "mu_s", -0.05, 0.3});
  const Form back = form_from_json(form_to_json(f));
  ASSERT_EQ(back.terms.size(), 4u);
  const std::vector<double> p = {19.07, 0.82, 0.11, 0.35, 0.02, 1.37, -1.0, 0.5, 0.3, 0.2};
  const Observation o = at(0.2, 0.1, 0.6);
  EXPECT_DOUBLE_EQ(evaluate(back, p, o), evaluate(f, p, o));
  EXPECT_EQ(back.terms[1].kind, TermKind::kHingeProduct);
  EXPECT_DOUBLE_EQ(back.terms[3].y0, -0.05);
}

TEST(Coupling, StudyShapedSetGetsEveryCouplingOnce) {
  const MeasurementSet s = measurements_from_columns(make_study_set({.n = 48, .seed = 3}));
  std::vector<std::string> terms;
  std::size_t tests = 0;
  for (const auto& c : coupling_candidates(s, {"mu_s", "mu_r"}, {})) {
    terms.push_back(c.term);
    tests += c.tests();
  }
  const std::vector<std::string> want = {
      "product(froude,mu_s)",    "interaction(froude,mu_s)", "ratio(froude,mu_s)",
      "ratio(froude,mu_s+0.05)", "ratio(froude,mu_s+0.1)",   "ratio(froude,mu_s+0.2)",
      "ratio(froude,mu_s+0.5)",  "hinge(mu_s)*froude",       "hinge_below(mu_s)*froude",
      "product(froude,mu_r)",    "interaction(froude,mu_r)", "ratio(froude,mu_r)",
      "ratio(froude,mu_r+0.05)", "ratio(froude,mu_r+0.1)",   "ratio(froude,mu_r+0.2)",
      "ratio(froude,mu_r+0.5)",  "hinge(mu_r)*froude",       "hinge_below(mu_r)*froude",
      "friction_slope(froude)"};
  EXPECT_EQ(terms, want);
  // 7 single tests and two hinges of 9 knees (48 distinct values) per friction, plus one.
  EXPECT_EQ(tests, 2u * (7u + 18u) + 1u);
  // All of them are among the diagnosis' candidates; none when the friction does not vary.
  std::size_t in_all = 0;
  for (const auto& c : generate_candidates(s, {}, nullptr))
    in_all += std::find(want.begin(), want.end(), c.term) != want.end();
  EXPECT_EQ(in_all, want.size());
  EXPECT_TRUE(coupling_candidates(s, {"drum_length_m"}, {}).empty());
}

bool names(const CandidateResult& e, const std::string& v) {
  return std::find(e.candidate.variables.begin(), e.candidate.variables.end(), v) !=
         e.candidate.variables.end();
}

// A set whose speed slope depends on one friction coefficient: the first accepted term couples
// the speed with that coefficient alone, and the cross-validated error falls to near the noise
// (0.1-0.3 deg per run: an RMS of about 0.22).
void expect_coupling_found(Coupling coupling, const std::string& m, const std::string& other) {
  for (std::size_t n : {48, 64}) {
    for (std::uint64_t seed : {1, 2, 3}) {
      const auto set =
          measurements_from_columns(make_study_set({.n = n, .seed = seed, .coupling = coupling}));
      const DiagnosisReport r = diagnose(set, refit_baseline());
      const std::string where = m + " n " + std::to_string(n) + " seed " + std::to_string(seed);
      ASSERT_FALSE(r.effects.empty()) << where << ": " << r.verdict;
      const CandidateResult& e = r.effects.front();
      EXPECT_TRUE(names(e, "froude") && names(e, m) && !names(e, other))
          << where << ": " << e.candidate.term;
      EXPECT_LT(e.p_bonferroni, 0.01) << where;
      EXPECT_LT(r.after.cv_rmse_deg, 0.5 * r.before.cv_rmse_deg) << where << ": " << r.verdict;
      EXPECT_LT(r.after.cv_rmse_deg, 0.3) << where;
    }
  }
}

TEST(Coupling, SpeedSlopeByMuSIsFoundAndNamed) {
  expect_coupling_found(Coupling::kMuS, "mu_s", "mu_r");
}

TEST(Coupling, SpeedSlopeByMuRIsFoundAndNamed) {
  expect_coupling_found(Coupling::kMuR, "mu_r", "mu_s");
}

TEST(Coupling, NothingClaimedOnSetsDrawnFromEquation3) {
  for (std::size_t n : {48, 56, 64}) {
    for (std::uint64_t seed : {11, 12}) {
      const auto set = measurements_from_columns(make_study_set({.n = n, .seed = seed}));
      const DiagnosisReport r = diagnose(set, refit_baseline());
      EXPECT_TRUE(r.effects.empty()) << "n " << n << " seed " << seed << ": " << r.verdict;
      EXPECT_EQ(r.remaining.verdict, "consistent with noise") << r.verdict;
    }
  }
}

}  // namespace
}  // namespace repose::model
