// The tiny drum end to end: a bed at rest has AoR about 0, and the dynamic AoR rises with
// sliding friction, with rolling friction and with speed (the paper's Fig. 6 trends).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "engine/drum/statistics.hpp"
#include "engine/drum/run.hpp"
#include "engine/drum/settle.hpp"

namespace repose::engine {
namespace {

class TinyDrum : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    preset_spec("tiny", &base_);
    RunControl c;
    SettleResult s = settle_bed(base_, c);
    ASSERT_EQ(s.status, RunStatus::kDone) << s.error;
    bed_ = new SettledBed(std::move(s.bed));
  }
  static void TearDownTestSuite() { delete bed_; }

  static double aor(double mu_s, double mu_r, double rpm) {
    DrumSpec spec = base_;
    spec.mu_s = mu_s;
    spec.mu_r = mu_r;
    spec.rpm = rpm;
    RunControl c;
    c.settled_bed = bed_;
    const DrumResult r = run_drum(spec, c);
    EXPECT_EQ(r.status, RunStatus::kDone) << r.error;
    return r.aor.mean_deg;
  }

  static DrumSpec base_;
  static SettledBed* bed_;
};

DrumSpec TinyDrum::base_;
SettledBed* TinyDrum::bed_ = nullptr;

TEST_F(TinyDrum, BedAtRestHasNoAngle) {
  Vec3 c{};
  double m = 0;
  for (std::size_t i = 0; i < bed_->radius_m.size(); ++i) {
    const double mi = std::pow(bed_->radius_m[i], 3);
    c += mi * bed_->position_m[i];
    m += mi;
  }
  EXPECT_LT(aor_from_centre_of_mass((1.0 / m) * c, Vec3{0, 0, -9.81}) * 180 / M_PI, 3.0);
  // Settled by the energy criterion, not stopped at settle_max_s.
  EXPECT_TRUE(bed_->settled) << "E_kin/E_el " << bed_->final_energy_ratio;
  EXPECT_LT(bed_->settle_time_s, base_.settle_max_s);
}

TEST_F(TinyDrum, AorRisesWithSlidingFriction) {
  EXPECT_GT(aor(0.8, 0.1, 20), aor(0.1, 0.1, 20) + 3.0);
}

TEST_F(TinyDrum, AorRisesWithRollingFriction) {
  EXPECT_GT(aor(0.5, 0.6, 20), aor(0.5, 0.02, 20) + 3.0);
}

TEST_F(TinyDrum, AorRisesWithSpeed) {
  // 10 and 60 rpm: Fr 0.064 and 0.40 in the 8 cm drum, about +10 deg by the paper's law. Slower
  // speeds slump in this small drum: within the preset's 5 s the bed turns less than half a
  // revolution, and the angle scatters by several degrees.
  EXPECT_GT(aor(0.5, 0.2, 60), aor(0.5, 0.2, 10) + 3.0);
}

struct Report {
  double wall_s, sim_s, fraction, eta_s;
};

// Every rotation report of one run from the cached bed, with its wall clock.
std::vector<Report> rotation_reports(const DrumSpec& spec, const SettledBed* bed,
                                     double* total_wall_s) {
  std::vector<Report> out;
  const auto t0 = std::chrono::steady_clock::now();
  auto since = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  RunControl c;
  c.settled_bed = bed;
  c.progress_interval_wall_s = 0.05;
  c.on_progress = [&](const RunProgress& p) {
    if (p.phase == "rotate") out.push_back({since(), p.sim_time_s, p.fraction, p.eta_s});
  };
  EXPECT_EQ(run_drum(spec, c).status, RunStatus::kDone);
  *total_wall_s = since();
  return out;
}

// Auto mode stops once steady: progress is measured against the soonest end the steady rule
// allows (onset + steady_window_s), not max_duration_s, and never goes back. The steady onset is
// found in hindsight, so the end can still come before the estimate: the last report is at least
// the fraction of the run done, well above the old measure against max_duration_s.
TEST_F(TinyDrum, AutoModeProgressRunsToTheSteadyEnd) {
  DrumSpec spec = base_;
  spec.mode = AorMode::kAuto;
  spec.steady_window_s = 1.0;
  spec.max_duration_s = 5.0;
  double total = 0;
  const auto reports = rotation_reports(spec, bed_, &total);
  ASSERT_GE(reports.size(), 5u);
  for (std::size_t i = 1; i < reports.size(); ++i)
    EXPECT_GE(reports[i].fraction, reports[i - 1].fraction);
  const double old_measure = reports.back().sim_s / spec.max_duration_s;
  EXPECT_GT(reports.back().fraction, 0.5);
  EXPECT_GT(reports.back().fraction, old_measure + 0.1);
  EXPECT_GE(reports.back().eta_s, 0.0);
  EXPECT_LT(reports.back().eta_s, 2.0 * total);
}

// Fixed mode: the fraction is the simulated time over duration_s, and the ETA is the time left
// at the phase's own rate so far: eta_s * sim_s / (duration_s - sim_s) is the wall time the phase
// has run. That implied wall time must advance between two reports by exactly what the test's
// own clock measured between them, however loaded the machine is (a prediction of the wall time
// really left is not testable: the rate changes when other processes come and go).
TEST_F(TinyDrum, FixedModeEtaIsTheTimeLeftAtTheRateSoFar) {
  DrumSpec spec = base_;
  spec.mode = AorMode::kFixed;
  spec.duration_s = 2.0;
  spec.stats_from_s = 1.0;
  double total = 0;
  const auto reports = rotation_reports(spec, bed_, &total);
  ASSERT_GE(reports.size(), 5u);
  auto implied_wall = [&](const Report& r) {
    return r.eta_s * r.sim_s / (spec.duration_s - r.sim_s);
  };
  for (const Report& r : reports) {
    EXPECT_NEAR(r.fraction, r.sim_s / spec.duration_s, 1e-12);
    EXPECT_LE(implied_wall(r), r.wall_s + 1e-3) << "the phase cannot have run longer than the run";
  }
  const Report& first = reports.front();
  const Report& mid = reports[reports.size() / 2];
  const double measured = mid.wall_s - first.wall_s;
  // Slack: the microseconds between the reporter's clock read and the callback's, and any
  // preemption between them.
  EXPECT_NEAR(implied_wall(mid) - implied_wall(first), measured, 0.02 + 0.02 * measured)
      << "reports at " << first.wall_s << " and " << mid.wall_s << " s of " << total;
}

TEST_F(TinyDrum, CancelStopsTheRun) {
  std::atomic<bool> cancel{true};
  RunControl c;
  c.settled_bed = bed_;
  c.cancel = &cancel;
  EXPECT_EQ(run_drum(base_, c).status, RunStatus::kCancelled);
}

}  // namespace
}  // namespace repose::engine
