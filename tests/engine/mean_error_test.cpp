// The standard error of an autocorrelated series' mean (mean_standard_error) against theory: an
// AR(1) process x_i = phi x_(i-1) + e_i has integrated autocorrelation time (1 + phi) / (1 - phi)
// samples, and the scatter of the means of independent realisations is what the estimate, made
// from one realisation, must predict (it stands for the seed-to-seed scatter of a run's mean).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/drum/progress.hpp"
#include "engine/drum/statistics.hpp"
#include "engine/random.hpp"
#include "tests/engine/ar1_series.hpp"

namespace repose::engine {
namespace {

TEST(MeanStandardError, IntegratedAutocorrelationTimeOfAr1) {
  Random rng(11);
  for (double phi : {0.0, 0.5, 0.8, 0.9}) {
    double tau = 0.0;
    mean_standard_error(ar1(rng, phi, 40000), &tau);
    const double theory = (1.0 + phi) / (1.0 - phi);
    EXPECT_NEAR(tau, theory, 0.12 * theory) << "phi " << phi;
  }
}

TEST(MeanStandardError, PredictsTheScatterOfIndependentMeans) {
  // 100-sample windows (10 s at 0.1 s), as a quick run's steady window.
  Random rng(3);
  for (double phi : {0.3, 0.7}) {
    const int runs = 600;
    double sum = 0.0, sum2 = 0.0, sem_sum = 0.0;
    for (int r = 0; r < runs; ++r) {
      const std::vector<double> y = ar1(rng, phi, 100);
      double m = 0.0;
      for (double v : y) m += v;
      m /= y.size();
      sum += m;
      sum2 += m * m;
      sem_sum += mean_standard_error(y);
    }
    const double scatter = std::sqrt((sum2 - sum * sum / runs) / (runs - 1));
    const double predicted = sem_sum / runs;
    // Short windows bias the estimate low (the window's own mean absorbs part of the
    // correlation); within 20 % at these correlations.
    EXPECT_NEAR(predicted, scatter, 0.2 * scatter) << "phi " << phi;
  }
}

TEST(MeanStandardError, DegenerateInputs) {
  double tau = 0.0;
  EXPECT_EQ(mean_standard_error({}, &tau), 0.0);
  EXPECT_EQ(tau, 1.0);
  EXPECT_EQ(mean_standard_error({40.0, 40.0, 40.0, 40.0}), 0.0);
  // An alternating series is anti-correlated: credited with no more than n independent samples.
  std::vector<double> alt;
  for (int i = 0; i < 100; ++i) alt.push_back(i % 2 ? 41.0 : 39.0);
  mean_standard_error(alt, &tau);
  EXPECT_EQ(tau, 1.0);
}

TEST(SteadyTarget, AnAutoRunStopsOnceItsMeanIsAsCertainAsAsked) {
  DrumSpec spec;
  spec.mode = AorMode::kAuto;
  spec.steady_window_s = 10.0;
  spec.max_duration_s = 60.0;
  SteadyState s;
  s.steady = true;
  s.from_s = 5.0;
  s.to_s = 15.0;
  s.sem = 0.4;
  EXPECT_TRUE(steady_target_met(spec, s));  // no target: the window's length alone
  spec.steady_sem_deg = 0.2;
  EXPECT_FALSE(steady_target_met(spec, s));
  // The window a 0.2 deg target needs: four times as long (sem falls as 1/sqrt(length)).
  EXPECT_NEAR(expected_rotation_end(spec, s, 15.0, 0.0), 5.0 + 40.0, 1e-9);
  s.sem = 0.19;
  EXPECT_TRUE(steady_target_met(spec, s));
  s.to_s = 14.0;  // too short, however certain
  EXPECT_FALSE(steady_target_met(spec, s));
  s.sem = 2.0;  // the bound holds whatever the target asks
  EXPECT_EQ(expected_rotation_end(spec, s, 14.0, 0.0), 60.0);
}

TEST(SteadyTarget, FindSteadyEstimatesTheErrorOfItsMean) {
  Random rng(8);
  std::vector<double> t, y = ar1(rng, 0.6, 400);
  for (int i = 1; i <= 400; ++i) t.push_back(0.1 * i);
  const SteadyState s = find_steady(t, y, 10);
  ASSERT_TRUE(s.steady);
  std::vector<double> stretch;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= s.from_s - 1e-9) stretch.push_back(y[i]);
  double tau = 0.0;
  EXPECT_EQ(s.sem, mean_standard_error(stretch, &tau));
  EXPECT_EQ(s.tau_samples, tau);
  EXPECT_GT(s.sem, 0.0);
}

}  // namespace
}  // namespace repose::engine
