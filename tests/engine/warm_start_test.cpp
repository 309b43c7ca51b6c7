// A warm start (RunControl::flow_start) rotates on from the flowing state another run ended in:
// the angle is there from the first sample instead of rising from a bed at rest, a run under
// other friction settles to its own angle, only a cold start sheds a spin-up (spin_up_s), and a
// state from another fill is refused.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/drum/run.hpp"
#include "engine/drum/settle.hpp"

namespace repose::engine {
namespace {

class WarmStart : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    preset_spec("tiny", &spec_);
    spec_.mu_s = 0.5;
    spec_.mu_r = 0.2;
    spec_.rpm = 20;
    RunControl c;
    SettleResult s = settle_bed(spec_, c);
    ASSERT_EQ(s.status, RunStatus::kDone) << s.error;
    bed_ = new SettledBed(std::move(s.bed));
    c.settled_bed = bed_;
    cold_ = new DrumResult(run_drum(spec_, c));
    ASSERT_EQ(cold_->status, RunStatus::kDone) << cold_->error;
  }
  static void TearDownTestSuite() {
    delete cold_;
    delete bed_;
  }
  static DrumSpec spec_;
  static SettledBed* bed_;
  static DrumResult* cold_;
};

DrumSpec WarmStart::spec_;
SettledBed* WarmStart::bed_ = nullptr;
DrumResult* WarmStart::cold_ = nullptr;

TEST_F(WarmStart, FlowsFromTheFirstSample) {
  ASSERT_EQ(cold_->flow_end.dem.position_m.size(), bed_->radius_m.size());
  EXPECT_DOUBLE_EQ(cold_->flow_end.rotation_time_s, cold_->sim_time_s);
  RunControl c;
  c.flow_start = &cold_->flow_end;
  const DrumResult warm = run_drum(spec_, c);
  ASSERT_EQ(warm.status, RunStatus::kDone) << warm.error;
  EXPECT_TRUE(warm.warm_start);
  const double band = 3.0 * cold_->aor.std_deg + 1.0;
  // From rest the first sample is far below the steady angle; warm, it is within its scatter.
  EXPECT_LT(cold_->aor_deg.front(), cold_->aor.mean_deg - band);
  EXPECT_NEAR(warm.aor_deg.front(), cold_->aor.mean_deg, band);
  EXPECT_NEAR(warm.aor.mean_deg, cold_->aor.mean_deg, 2.0 * (cold_->aor.std_deg + 0.5));
  EXPECT_DOUBLE_EQ(warm.flow_end.rotation_time_s, cold_->sim_time_s + warm.sim_time_s);
}

TEST_F(WarmStart, OtherFrictionSettlesToItsOwnAngle) {
  DrumSpec low = spec_;
  low.mu_s = 0.1;
  low.mu_r = 0.02;
  RunControl c;
  c.settled_bed = bed_;
  const DrumResult cold_low = run_drum(low, c);
  c.settled_bed = nullptr;
  c.flow_start = &cold_->flow_end;
  const DrumResult warm_low = run_drum(low, c);
  ASSERT_EQ(warm_low.status, RunStatus::kDone) << warm_low.error;
  ASSERT_GT(cold_->aor.mean_deg - cold_low.aor.mean_deg, 5.0) << "the two frictions differ";
  EXPECT_NEAR(warm_low.aor.mean_deg, cold_low.aor.mean_deg, 2.0 * (cold_low.aor.std_deg + 0.5));
  EXPECT_LT(std::abs(warm_low.aor.mean_deg - cold_low.aor.mean_deg),
            std::abs(warm_low.aor.mean_deg - cold_->aor.mean_deg))
      << "nearer its own friction's angle than the state's";
}

TEST_F(WarmStart, OnlyAColdStartShedsItsSpinUp) {
  DrumSpec floored = spec_;
  floored.spin_up_s = 2.5;  // of tiny's at most 5 s, with its 2 s window
  RunControl c;
  c.settled_bed = bed_;
  const DrumResult cold = run_drum(floored, c);
  ASSERT_EQ(cold.status, RunStatus::kDone) << cold.error;
  ASSERT_TRUE(cold.aor.steady);
  EXPECT_GE(cold.aor.from_s, 2.5 - 1e-9);
  EXPECT_GE(cold.sim_time_s, 2.5 + 2.0 - 1e-9);
  // The same spec from the flowing state: no spin-up to shed, so its window may begin at once.
  c.flow_start = &cold_->flow_end;
  const DrumResult warm = run_drum(floored, c);
  ASSERT_EQ(warm.status, RunStatus::kDone) << warm.error;
  ASSERT_TRUE(warm.aor.steady);
  EXPECT_LT(warm.aor.from_s, 2.5);
}

TEST_F(WarmStart, RefusesAStateFromAnotherFill) {
  DrumSpec other = spec_;
  other.seed = spec_.seed + 1;
  RunControl c;
  c.flow_start = &cold_->flow_end;
  const DrumResult r = run_drum(other, c);
  EXPECT_EQ(r.status, RunStatus::kInvalid);
  EXPECT_NE(r.error.find("fill_key"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace repose::engine
