// The fill-to-fill error (model/fill_error.hpp): replicate runs from fresh fills compared with
// their own errors, against the six `coarse` fills of docs/data/spin_up.csv and against data
// drawn with a known fill component.
#include "model/fill_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "model/form.hpp"
#include "model/observation.hpp"

namespace repose::model {
namespace {

Observation run(double mu_s, double mu_r, double rpm, double aor, double sd) {
  Observation o;
  o.mu_s = mu_s;
  o.mu_r = mu_r;
  o.drum_diameter_m = 0.14;
  o.froude = froude_from_rpm(rpm, 0.14);
  o.aor_deg = aor;
  o.sd_deg = sd;
  return o;
}

// docs/data/spin_up.csv, 20 rpm: six fills' means over 15-30 s and their own standard errors.
std::vector<Observation> spin_up_20_rpm() {
  const double mean[] = {41.8713, 41.3525, 41.7873, 41.5475, 41.4126, 42.0611};
  const double sem[] = {0.1519, 0.1222, 0.1592, 0.1347, 0.1545, 0.1454};
  std::vector<Observation> out;
  for (int i = 0; i < 6; ++i) out.push_back(run(0.8, 0.35, 20, mean[i], sem[i]));
  return out;
}

TEST(FillError, SixCoarseFillsScatterMoreThanTheirOwnErrorsSay) {
  const FillError e = fill_error(spin_up_20_rpm());
  EXPECT_EQ(e.groups, 1);
  EXPECT_EQ(e.dof, 5);
  // Cochran's Q by hand: inverse-variance mean 41.667, Q = 19.72; P(chi2_5 > 19.72) = 0.0014.
  EXPECT_NEAR(e.chi2, 19.72, 0.01);
  EXPECT_NEAR(e.p_value, 0.0014, 0.0002);
  EXPECT_TRUE(e.applied);
  // The component makes Q equal its dof; the raw scatter (sd 0.279) less the own error (0.145)
  // in quadrature is 0.24.
  EXPECT_NEAR(e.fill_sd_deg, 0.24, 0.04);
  double sw = 0, swx = 0;
  const auto runs = spin_up_20_rpm();
  for (const auto& o : runs) {
    const double w = 1 / (o.sd_deg * o.sd_deg + e.fill_sd_deg * e.fill_sd_deg);
    sw += w;
    swx += w * o.aor_deg;
  }
  double q = 0;
  for (const auto& o : runs) {
    q += std::pow(o.aor_deg - swx / sw, 2) / (o.sd_deg * o.sd_deg + e.fill_sd_deg * e.fill_sd_deg);
  }
  EXPECT_NEAR(q, 5.0, 1e-6);
}

// 12 points, 5 fills each, own errors 0.1 deg; fills scatter by `fill_sd` on top.
std::vector<Observation> drawn(double fill_sd, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> own(0, 0.1), fill(0, fill_sd > 0 ? fill_sd : 1);
  std::vector<Observation> out;
  for (int p = 0; p < 12; ++p) {
    const double mu_s = 0.1 + 0.07 * p, mu_r = 0.05 + 0.04 * p, rpm = 5 + 2 * p;
    for (int f = 0; f < 5; ++f) {
      const double extra = fill_sd > 0 ? fill(rng) : 0.0;
      out.push_back(run(mu_s, mu_r, rpm, 35 + p + extra + own(rng), 0.1));
    }
  }
  return out;
}

TEST(FillError, RecoversAKnownFillComponentAndClaimsNoneWithoutOne) {
  const FillError with = fill_error(drawn(0.3, 7));
  EXPECT_EQ(with.groups, 12);
  EXPECT_EQ(with.dof, 48);
  EXPECT_TRUE(with.applied);
  EXPECT_NEAR(with.fill_sd_deg, 0.3, 0.08);
  int claimed = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) claimed += fill_error(drawn(0, seed)).applied;
  EXPECT_LE(claimed, 6);  // alpha 0.05 over 40 null sets: 2 expected
}

TEST(FillError, WithoutReplicatesTheOwnErrorsAreUsedAndSaidSo) {
  std::vector<Observation> single = {run(0.5, 0.1, 10, 33, 0.2), run(0.6, 0.1, 10, 34, 0.2)};
  const FillError e = fill_error(single);
  EXPECT_EQ(e.groups, 0);
  EXPECT_FALSE(e.applied);
  EXPECT_NE(e.in_words.find("no replicate"), std::string::npos);
}

TEST(FillError, AFitWeighsEveryRunByItsWidenedErrorAndSaysSo) {
  // The paper's model at 16 points, 4 fills each, with a 0.4 deg fill component.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> fill(0, 0.4), own(0, 0.1);
  std::vector<Observation> data;
  const Form form = base_form();
  for (int p = 0; p < 16; ++p) {
    const double mu_s = 0.1 + 0.06 * p, mu_r = 0.05 + 0.06 * (15 - p), rpm = 5 + (p % 4) * 8;
    Observation o = run(mu_s, mu_r, rpm, 0, 0.1);
    const double truth =
        35.88 * (1 + 0.616 * o.froude) *
        (1 + 0.04 * mu_s * mu_s * (mu_r + 0.1) / ((mu_s * mu_s + 0.3) * (mu_r + 0.3)));
    for (int f = 0; f < 4; ++f) {
      o.aor_deg = truth + fill(rng) + own(rng);
      data.push_back(o);
    }
  }
  const Model m = fit_with_fill_error(form, data);
  EXPECT_GT(m.stats.fill_sd_deg, 0.25);
  EXPECT_LT(m.stats.fill_sd_deg, 0.6);
  EXPECT_NE(m.stats.error_model.find("fill component"), std::string::npos);
  // With the widened errors the fit's chi-square per dof is near 1 (it is ~17 with the own ones).
  EXPECT_LT(m.stats.chi2_dof, 2.0);
  EXPECT_GT(fit(form, data).stats.chi2_dof, 5.0);
}

}  // namespace
}  // namespace repose::model
