#include "model/invert.hpp"

#include <gtest/gtest.h>

#include "model/reference_models.hpp"

namespace repose::model {
namespace {

std::vector<Observation> measured_at(const Model& m, double mu_s, double mu_r, double sd) {
  std::vector<Observation> out;
  for (double rpm : {5.0, 10.0, 20.0, 30.0}) {
    Observation o;
    o.froude = froude_from_rpm(rpm, 0.14);
    o.mu_s = mu_s;
    o.mu_r = mu_r;
    o.aor_deg = evaluate(m.form, std::span<const double>(m.params.data(), 6), o);
    o.sd_deg = sd;
    o.mu_s = o.mu_r = 0.0;  // calibrate must not read them
    out.push_back(o);
  }
  return out;
}

TEST(Calibrate, RoundTripRecoversMuRAtThePriorMuS) {
  const Model m = *reference_model("paper");
  const auto data = measured_at(m, 0.8, 0.35, 0.3);
  CalibrateOptions opt;
  opt.prior_mu_s = 0.8;
  const Calibration cal = calibrate(m, data, opt);
  ASSERT_TRUE(cal.found);
  EXPECT_TRUE(cal.prior_on_locus);
  EXPECT_NEAR(cal.chosen.mu_s, 0.8, 1e-12);
  EXPECT_NEAR(cal.chosen.mu_r, 0.35, 2e-3);
  EXPECT_LT(cal.chosen.mu_r_lo, 0.35);
  EXPECT_GT(cal.chosen.mu_r_hi, 0.35);
  EXPECT_NEAR(cal.chi2_min, 0.0, 1e-6);
  EXPECT_EQ(cal.dof, 3);
  EXPECT_TRUE(cal.separable);
  EXPECT_NEAR(cal.friction_factor,
              friction_factor(std::span<const double>(m.params.data(), 6), 0.8, 0.35), 1e-9);
}

TEST(Calibrate, LocusIsACurveOfEqualFrictionFactor) {
  const Model m = *reference_model("paper");
  const std::span<const double> p(m.params.data(), 6);
  const Calibration cal = calibrate(m, measured_at(m, 0.8, 0.35, 0.3));
  ASSERT_GT(cal.locus.size(), 10u);
  const double target = friction_factor(p, 0.8, 0.35);
  double lo_mu_s = 1.0, hi_mu_s = 0.0;
  for (const LocusPoint& pt : cal.locus) {
    // Interior minima hit P exactly; at the box edge (mu_r = 1) P may differ within the error.
    const double tol = pt.mu_r < 0.999 ? 1e-3 : std::sqrt(kDeltaChi2One95) * cal.friction_factor_se;
    EXPECT_NEAR(friction_factor(p, pt.mu_s, pt.mu_r), target, tol) << pt.mu_s;
    EXPECT_LE(pt.mu_r_lo, pt.mu_r);
    EXPECT_GE(pt.mu_r_hi, pt.mu_r);
    lo_mu_s = std::min(lo_mu_s, pt.mu_s);
    hi_mu_s = std::max(hi_mu_s, pt.mu_s);
  }
  EXPECT_LT(lo_mu_s, 0.6);  // a whole range of (mu_s, mu_r) matches: the paper's finding
  EXPECT_GT(hi_mu_s, 0.95);
  EXPECT_NE(cal.identifiability.find("friction factor"), std::string::npos);
  EXPECT_NE(cal.identifiability.find("never mu_s and mu_r separately"), std::string::npos);
}

TEST(Calibrate, PriorOffTheLocusFallsBackToTheNearestPoint) {
  const Model m = *reference_model("paper");
  // A high friction factor is only reachable at large mu_s.
  const auto data = measured_at(m, 1.0, 1.0, 0.2);
  CalibrateOptions opt;
  opt.prior_mu_s = 0.1;
  const Calibration cal = calibrate(m, data, opt);
  ASSERT_TRUE(cal.found);
  EXPECT_FALSE(cal.prior_on_locus);
  EXPECT_GT(cal.chosen.mu_s, 0.5);
}

TEST(Calibrate, AFormCouplingSpeedAndFrictionIsNotCalledSeparable) {
  Model m = *reference_model("paper");
  m.form.terms.push_back({"k_fs", TermKind::kProduct, "froude", 0.0, "mu_s", 0.0});
  m.params.conservativeResize(7);
  m.params[6] = 2.0;
  m.covariance = Eigen::MatrixXd::Zero(7, 7);
  std::vector<Observation> data;
  for (double rpm : {5.0, 10.0, 20.0, 30.0}) {
    Observation o;
    o.froude = froude_from_rpm(rpm, 0.14);
    o.mu_s = 0.8;
    o.mu_r = 0.35;
    o.aor_deg = evaluate(m.form, std::span<const double>(m.params.data(), 7), o);
    o.sd_deg = 0.3;
    data.push_back(o);
  }
  const Calibration cal = calibrate(m, data);
  EXPECT_FALSE(cal.separable);
  EXPECT_EQ(cal.dof, 2);
  EXPECT_TRUE(std::isnan(cal.friction_factor));
  EXPECT_NE(cal.identifiability.find("couples speed and friction"), std::string::npos);
  ASSERT_TRUE(cal.found);
  EXPECT_NEAR(cal.chosen.mu_r, 0.35, 2e-3);
}

TEST(Calibrate, RejectsEmptyAndBadSd) {
  const Model m = *reference_model("paper");
  EXPECT_THROW(calibrate(m, {}), std::invalid_argument);
  auto data = measured_at(m, 0.8, 0.35, 0.3);
  data[1].sd_deg = -1;
  EXPECT_THROW(calibrate(m, data), std::invalid_argument);
}

TEST(RpmForTarget, RoundTripAndUnreachable) {
  const Model m = *reference_model("paper-table4");
  Observation at;
  at.mu_s = 0.8;
  at.mu_r = 0.35;
  Observation q = at;
  q.froude = froude_from_rpm(17.0, 0.14);
  const double target = evaluate(m.form, std::span<const double>(m.params.data(), 6), q);
  const SpeedSolution s = rpm_for_target(m, at, target);
  ASSERT_TRUE(s.reachable) << s.message;
  EXPECT_NEAR(s.rpm, 17.0, 1e-6);

  const SpeedSolution no = rpm_for_target(m, at, 60.0);
  EXPECT_FALSE(no.reachable);
  EXPECT_NEAR(no.aor_range_deg.lo, 36.86, 0.01);  // Table 4 column at 5 and 30 rpm
  EXPECT_NEAR(no.aor_range_deg.hi, 41.75, 0.01);
  EXPECT_NEAR(no.rpm_range.lo, 5.0, 1e-9);
  EXPECT_NEAR(no.rpm_range.hi, 30.0, 1e-9);
  EXPECT_NE(no.message.find("unreachable"), std::string::npos);
}

}  // namespace
}  // namespace repose::model
