// The bridge from a cheap preset to a faithful one (model/bridge.hpp), on data drawn from the
// paper's eq. 3 with a known difference between the two "presets": the level form it picks, the
// size of the correction, that nothing more is claimed, and that its intervals cover the spread
// of the prediction over repeated cheap and faithful studies (the cheap fit's uncertainty
// included).
#include "model/bridge.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "model/fill_error.hpp"
#include "model/predict.hpp"
#include "model/reference_models.hpp"

namespace repose::model {
namespace {

const Model& paper() {
  static const Model m = *reference_model("paper");
  return m;
}

double paper_aor(const Observation& o) {
  const Eigen::VectorXd& p = paper().params;
  return evaluate(paper().form, std::span<const double>(p.data(), p.size()), o);
}

// n runs spread over the study's box (mu 0.05-1, 5-30 rpm), AoR = truth(eq. 3) + noise.
template <class Truth>
std::vector<Observation> runs(int n, double noise_deg, std::mt19937_64& rng, Truth truth) {
  std::uniform_real_distribution<double> mu(0.05, 1.0), rpm(5.0, 30.0);
  std::normal_distribution<double> err(0.0, noise_deg);
  std::vector<Observation> out;
  for (int i = 0; i < n; ++i) {
    Observation o;
    o.mu_s = mu(rng);
    o.mu_r = mu(rng);
    o.froude = froude_from_rpm(rpm(rng), 0.14);
    o.sd_deg = noise_deg;
    o.aor_deg = truth(o) + err(rng);
    out.push_back(o);
  }
  return out;
}

Model cheap_fit(const std::vector<Observation>& rows) {
  Model m = fit_with_fill_error(base_form(), rows);
  m.rests_on = {{"cheap", rows.size(), "fit"}};
  return m;
}

MeasurementSet set_of(std::vector<Observation> rows) {
  MeasurementSet s;
  s.name = "faithful";
  s.rows = std::move(rows);
  s.sd_given = true;
  return s;
}

TEST(Bridge, AShiftedPresetIsBridgedByAShiftAndNothingElse) {
  std::mt19937_64 rng(7);
  const Model cheap = cheap_fit(runs(48, 0.15, rng, paper_aor));
  const auto shifted = [](const Observation& o) { return paper_aor(o) - 2.0; };
  const BridgeReport b = bridge(cheap, set_of(runs(12, 0.15, rng, shifted)), "faithful");
  EXPECT_EQ(b.level, "shift");
  EXPECT_LT(b.shift_cv_rmse_deg, b.scale_cv_rmse_deg);
  EXPECT_TRUE(b.selection.effects.empty()) << b.selection.verdict;
  EXPECT_NEAR(b.model.param("k_level"), -2.0, 3 * b.model.std_errors()[6]);
  EXPECT_NEAR(b.model.param("a"), cheap.param("a"), 1e-12);  // the shape is the cheap fit's
  ASSERT_EQ(b.model.rests_on.size(), 2u);
  EXPECT_EQ(b.model.rests_on[0].preset, "cheap");
  EXPECT_EQ(b.model.rests_on[0].runs, 48u);
  EXPECT_EQ(b.model.rests_on[0].role, "shape");
  EXPECT_EQ(b.model.rests_on[1].preset, "faithful");
  EXPECT_EQ(b.model.rests_on[1].runs, 12u);
  // With 12 runs, eq. 3 alone cannot match a 6-parameter shape learned from 48 runs plus a level.
  EXPECT_TRUE(b.preferred);
  // Held out: the bridge predicts fresh faithful runs to about their noise.
  const std::vector<Observation> fresh = runs(40, 0.15, rng, shifted);
  double sum2 = 0.0;
  for (const Observation& o : fresh) {
    const double r = o.aor_deg - predict(b.model, o).aor_deg;
    sum2 += r * r;
  }
  EXPECT_LT(std::sqrt(sum2 / fresh.size()), 0.3);
}

TEST(Bridge, AScaledPresetIsBridgedByAScale) {
  std::mt19937_64 rng(11);
  const Model cheap = cheap_fit(runs(48, 0.15, rng, paper_aor));
  const auto scaled = [](const Observation& o) { return 0.9 * paper_aor(o); };
  const BridgeReport b = bridge(cheap, set_of(runs(12, 0.15, rng, scaled)), "faithful");
  EXPECT_EQ(b.level, "scale");
  EXPECT_NEAR(b.model.param("a") / cheap.param("a"), 0.9, 0.01);
  EXPECT_EQ(parameter_index(b.model.form, "k_level"), -1);
}

TEST(Bridge, ASpeedFrictionCouplingTheCheapPresetLacksIsFoundOnTheFaithfulRuns) {
  std::mt19937_64 rng(5);
  const Model cheap = cheap_fit(runs(48, 0.15, rng, paper_aor));
  // The faithful preset's speed slope grows at low sliding friction.
  const auto coupled = [](const Observation& o) {
    return paper_aor(o) * (1.0 - 1.5 * (o.froude - 0.15) * (o.mu_s - 0.5)) - 2.0;
  };
  const BridgeReport b = bridge(cheap, set_of(runs(40, 0.15, rng, coupled)), "faithful");
  ASSERT_FALSE(b.selection.effects.empty()) << b.selection.verdict;
  const auto& v = b.selection.effects.front().candidate.variables;
  EXPECT_NE(std::find(v.begin(), v.end(), "froude"), v.end()) << b.selection.verdict;
  EXPECT_NE(std::find(v.begin(), v.end(), "mu_s"), v.end()) << b.selection.verdict;
  EXPECT_LT(b.selection.after.cv_rmse_deg, 0.6 * b.selection.before.cv_rmse_deg);
}

TEST(Bridge, IntervalsCoverTheCheapFitsUncertainty) {
  // Over repeated studies (fresh cheap and faithful noise each time), the spread of the bridged
  // prediction at one query must match its stated standard error; without the cheap fit's
  // covariance the stated error would be the correction's alone, far too small. The spread is
  // taken over the studies whose bridge chose the true level form (a shift): the covariance is
  // that of the chosen form, and the choice's own error is not in it (docs/study.md says so).
  std::mt19937_64 rng(3);
  const auto shifted = [](const Observation& o) { return paper_aor(o) - 2.0; };
  Observation q;
  q.mu_s = 0.1;
  q.mu_r = 0.1;
  q.froude = froude_from_rpm(5.0, 0.14);
  std::vector<double> values;
  double se2 = 0.0, se2_correction = 0.0;
  const int repeats = 150;
  for (int r = 0; r < repeats; ++r) {
    const Model cheap = cheap_fit(runs(60, 0.5, rng, paper_aor));
    const BridgeReport b = bridge(cheap, set_of(runs(10, 0.2, rng, shifted)), "faithful");
    if (b.level != "shift") continue;
    const Prediction p = predict(b.model, q);
    values.push_back(p.aor_deg);

    se2 += p.se_mean_deg * p.se_mean_deg;
    // The correction's own error: the level's variance from the faithful fit alone.
    const int k = parameter_index(b.selection.after_model.form, "k_level");
    if (k >= 0) se2_correction += b.selection.after_model.covariance(k, k);
  }
  const double n = static_cast<double>(values.size());
  EXPECT_GT(n, 0.75 * repeats);  // the true form is chosen most of the time
  double mean = 0.0;
  for (double v : values) mean += v / n;
  double var = 0.0;
  for (double v : values) var += (v - mean) * (v - mean) / (n - 1);
  const double stated = std::sqrt(se2 / n);
  EXPECT_NEAR(mean, paper_aor(q) - 2.0, 3 * std::sqrt(var / n));
  EXPECT_NEAR(std::sqrt(var), stated, 0.2 * stated);
  EXPECT_GT(stated, 1.5 * std::sqrt(se2_correction / n));
}

}  // namespace
}  // namespace repose::model
