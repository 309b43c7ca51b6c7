// The auto-mode steady window against numbers known in advance: its floor in drum turns (60 / rpm
// s each), trim_drift, which must remove a decaying spin-up that the moving-window band lets
// in, leaving the true mean, while leaving a stationary series' window alone, and the spin-up
// floor of a cold start, which sheds what is too small for the drift test to see.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/drum/progress.hpp"
#include "engine/drum/spec.hpp"
#include "engine/drum/statistics.hpp"
#include "engine/random.hpp"
#include "tests/engine/ar1_series.hpp"

namespace repose::engine {
namespace {

DrumSpec preset(const char* name, double rpm) {
  DrumSpec s;
  EXPECT_TRUE(preset_spec(name, &s));
  s.rpm = rpm;
  return s;
}

TEST(SteadyWindow, SpansTwoDrumTurnsInTheStudyPresets) {
  // quick: 10 s or 2 turns; coarse: 6 s or 2 turns (one turn is 60 / rpm s).
  EXPECT_DOUBLE_EQ(preset("quick", 5).steady_window_needed_s(), 24.0);
  EXPECT_DOUBLE_EQ(preset("quick", 10).steady_window_needed_s(), 12.0);
  EXPECT_DOUBLE_EQ(preset("quick", 20).steady_window_needed_s(), 10.0);
  EXPECT_DOUBLE_EQ(preset("coarse", 5).steady_window_needed_s(), 24.0);
  EXPECT_DOUBLE_EQ(preset("coarse", 20).steady_window_needed_s(), 6.0);
  EXPECT_DOUBLE_EQ(preset("coarse", 30).steady_window_needed_s(), 6.0);
  EXPECT_DOUBLE_EQ(preset("paper", 5).steady_window_needed_s(), 10.0);  // no floor
}

TEST(SteadyWindow, BeginsFiveSecondsIntoAColdStartOfTheStudyPresets) {
  EXPECT_DOUBLE_EQ(preset("coarse", 20).steady_window_earliest_s(false), 5.0);
  EXPECT_DOUBLE_EQ(preset("quick", 20).steady_window_earliest_s(false), 5.0);
  EXPECT_DOUBLE_EQ(preset("coarse", 20).steady_window_earliest_s(true), 0.0);
  // Progress expects a cold run's window from 5 s on: 5 + 6 s at 20 rpm, steady or not yet.
  DrumSpec spec = preset("coarse", 20);
  spec.steady_sem_deg = 0.0;
  EXPECT_NEAR(expected_rotation_end(spec, SteadyState{}, 1.0, 5.0), 11.0, 1e-9);
  SteadyState early;
  early.steady = true;
  early.from_s = 2.0;
  early.to_s = 4.0;
  EXPECT_NEAR(expected_rotation_end(spec, early, 4.0, 5.0), 11.0, 1e-9);
}

TEST(SteadyWindow, ASlowDrumIsNotDoneBeforeItsTurns) {
  DrumSpec spec = preset("quick", 5);
  spec.steady_sem_deg = 0.0;
  SteadyState s;
  s.steady = true;
  s.from_s = 3.0;
  s.to_s = 3.0 + 12.0;  // one turn: longer than steady_window_s, shorter than two turns
  EXPECT_FALSE(steady_window_complete(spec, s));
  EXPECT_NEAR(expected_rotation_end(spec, s, s.to_s, 0.0), 3.0 + 24.0, 1e-9);
  s.to_s = 3.0 + 24.0;
  EXPECT_TRUE(steady_window_complete(spec, s));
  EXPECT_TRUE(steady_target_met(spec, s));
}

TEST(SteadyWindow, TurnsThatCannotFitTheRunAreRefusedByName) {
  DrumSpec spec = preset("quick", 1);  // 2 turns = 120 s, beyond max_duration_s = 60 s
  const auto err = spec.validate();
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->field, "steady_window_turns");
  EXPECT_EQ(err->allowed, "below max_duration_s x rpm / 60 (1)");
  spec.steady_window_turns = 0.5;
  EXPECT_FALSE(spec.validate().has_value());
}

// t = 0.1, 0.2, ... s: AR(1) noise (phi 0.3, sd 0.52 deg) about 40 deg plus a spin-up of
// `amplitude` deg decaying with time constant decay_s.
struct Series {
  std::vector<double> t, y;
};
Series spun_up(Random& rng, int n, double amplitude, double decay_s) {
  Series s;
  s.y = ar1(rng, 0.3, n, 0.0);
  for (int i = 0; i < n; ++i) {
    s.t.push_back(0.1 * (i + 1));
    s.y[i] = 40.0 + 0.5 * s.y[i] + amplitude * std::exp(-s.t[i] / decay_s);
  }
  return s;
}

TEST(TrimDrift, RemovesADecayingSpinUpThatTheBandLetsIn) {
  // 40 s of series whose spin-up of 3 deg decays over 6 s: the band (2 sigma of 1 s means)
  // accepts much of the decay, and its mean reads high; trimmed, the mean is within the decay's
  // own tail (0.05 deg or less past 20 s) of the true 40 deg.
  Random rng(21);
  const int runs = 200;
  double bias_band = 0.0, bias_trimmed = 0.0, onset_band = 0.0, onset_trimmed = 0.0;
  for (int k = 0; k < runs; ++k) {
    const Series s = spun_up(rng, 400, 3.0, 6.0);
    const SteadyState band = find_steady(s.t, s.y, 10);
    const SteadyState trimmed = trim_drift(s.t, s.y, band, 10);
    ASSERT_TRUE(trimmed.steady);
    EXPECT_GE(trimmed.from_s, band.from_s);
    bias_band += (band.mean - 40.0) / runs;
    bias_trimmed += (trimmed.mean - 40.0) / runs;
    onset_band += band.from_s / runs;
    onset_trimmed += trimmed.from_s / runs;
  }
  // Each mean has a standard error of about 0.05 deg; over 200 runs the average's is 0.004.
  EXPECT_GT(bias_band, 0.1) << "onset " << onset_band << " s: the band must let the decay in";
  EXPECT_LT(std::fabs(bias_trimmed), 0.06) << "onset " << onset_trimmed << " s";
  EXPECT_GT(onset_trimmed, onset_band);
}

TEST(TrimDrift, LeavesAStationaryWindowAlmostAlways) {
  // No drift: the halves differ by more than 3 standard errors in about 0.3 % of windows if the
  // standard errors are right; allow for their estimation noise on halves of a few seconds.
  Random rng(22);
  const int runs = 400;
  int trimmed_runs = 0;
  for (int k = 0; k < runs; ++k) {
    const Series s = spun_up(rng, 400, 0.0, 1.0);
    const SteadyState band = find_steady(s.t, s.y, 10);
    const SteadyState trimmed = trim_drift(s.t, s.y, band, 10);
    if (trimmed.from_s > band.from_s) ++trimmed_runs;
    if (trimmed.drift_sd > 0.0) {  // tested: the window left holds no drift
      EXPECT_LE(std::fabs(trimmed.drift), kDriftSigmas * trimmed.drift_sd);
    }
  }
  EXPECT_LE(trimmed_runs, runs * 3 / 100);
}

// The auto-mode stop of a cold start, sample by sample: the first stretch (after shedding
// earliest_s of spin-up, then trim_drift) that spans window_s.
SteadyState stop_of(const Series& s, double window_s, double earliest_s) {
  Series head;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    head.t.push_back(s.t[i]);
    head.y.push_back(s.y[i]);
    SteadyState st = find_steady(head.t, head.y, 10);
    st = shed_spin_up(head.t, head.y, st, earliest_s);
    st = trim_drift(head.t, head.y, st, 10);
    if (st.steady && st.to_s - st.from_s >= window_s - 1e-9) return st;
  }
  return SteadyState{};
}

TEST(ShedSpinUp, ASpinUpTooSmallForTheDriftTestIsShedByTheFloor) {
  // A 0.6 deg spin-up decaying over 4 s under 0.5 deg of noise, stopped at the first 6 s
  // window (coarse at 20 rpm): the halves of a 6 s window are too noisy for the drift test to
  // see it, so the window reads high. From 10 s on, what is left of the decay averages 0.03 deg.
  Random rng(24);
  const int runs = 200;
  double bias_cold = 0.0, bias_shed = 0.0;
  for (int k = 0; k < runs; ++k) {
    const Series s = spun_up(rng, 400, 0.6, 4.0);
    const SteadyState cold = stop_of(s, 6.0, 0.0);
    const SteadyState shed = stop_of(s, 6.0, 10.0);
    ASSERT_TRUE(cold.steady && shed.steady);
    EXPECT_GE(shed.from_s, 10.0 - 1e-9);
    bias_cold += (cold.mean - 40.0) / runs;
    bias_shed += (shed.mean - 40.0) / runs;
  }
  // Each window's mean has a standard error of about 0.09 deg; the average's, 0.006.
  EXPECT_GT(bias_cold, 0.15);
  EXPECT_LT(std::fabs(bias_shed - 0.026), 0.025);
}

TEST(ShedSpinUp, CutsOnlyAStretchThatBeginsBeforeTheFloor) {
  Random rng(25);
  const Series s = spun_up(rng, 100, 0.0, 1.0);  // 0.1-10 s
  SteadyState early;
  early.steady = true;
  early.from_s = 2.0;
  const SteadyState cut = shed_spin_up(s.t, s.y, early, 4.0);
  ASSERT_TRUE(cut.steady);
  EXPECT_NEAR(cut.from_s, 4.0, 1e-9);
  EXPECT_NEAR(cut.to_s, 10.0, 1e-9);
  double mean = 0.0, std = 0.0;
  window_stats(s.t, s.y, 4.0, 10.0, &mean, &std);
  EXPECT_DOUBLE_EQ(cut.mean, mean);
  EXPECT_DOUBLE_EQ(cut.std, std);
  SteadyState late = early;
  late.from_s = 5.0;
  EXPECT_EQ(shed_spin_up(s.t, s.y, late, 4.0).from_s, 5.0);
  // Fewer than two samples past the floor: not steady yet.
  EXPECT_FALSE(shed_spin_up(s.t, s.y, early, 9.95).steady);
  EXPECT_FALSE(shed_spin_up(s.t, s.y, SteadyState{}, 4.0).steady);
}

TEST(FixedWindow, IsSteadyWhenItsHalvesAgreeWhateverTheLastMovingWindow) {
  // 30 s about 40 deg whose last second happens to be quiet and 0.3 deg low: the band rule,
  // whose reference is that one window, puts the onset in the last second; the halves of the
  // 15-30 s window agree, so the paper's window is steady.
  DrumSpec spec = preset("paper", 20);  // fixed: 30 s, statistics over 15-30 s
  Random rng(26);
  Series s = spun_up(rng, 300, 0.0, 1.0);
  for (int i = 290; i < 300; ++i) s.y[i] = 39.7 + (i % 2 == 0 ? 0.01 : -0.01);
  const SteadyState band = find_steady(s.t, s.y, 10);
  EXPECT_GT(band.from_s, 29.0);
  const AorStats a = aor_statistics(spec, s.t, s.y, band);
  EXPECT_TRUE(a.steady);
  EXPECT_NEAR(a.mean_deg, 40.0, 0.1);
  // A window that drifts by 1.5 deg is not steady by either test.
  Series ramp = spun_up(rng, 300, 0.0, 1.0);
  for (std::size_t i = 0; i < ramp.y.size(); ++i) ramp.y[i] += 0.1 * ramp.t[i];
  const SteadyState ramp_band = find_steady(ramp.t, ramp.y, 10);
  EXPECT_GT(ramp_band.from_s, 15.0);
  EXPECT_FALSE(aor_statistics(spec, ramp.t, ramp.y, ramp_band).steady);
}

TEST(TrimDrift, ANonSteadyOrShortStretchIsLeftAsItIs) {
  Random rng(23);
  const Series s = spun_up(rng, 15, 0.0, 1.0);
  SteadyState not_steady;
  EXPECT_FALSE(trim_drift(s.t, s.y, not_steady, 10).steady);
  const SteadyState band = find_steady(s.t, s.y, 5);  // 15 samples: too few to halve at 10
  const SteadyState out = trim_drift(s.t, s.y, band, 10);
  EXPECT_EQ(out.from_s, band.from_s);
  EXPECT_EQ(out.mean, band.mean);
}

}  // namespace
}  // namespace repose::engine
