// Engine tracing of an effect end to end on a shrunken tiny drum (seconds of simulated time):
// the runs happen at the measured Froude numbers, the effect's size is fitted to them and
// applied to the measurements. Slow: real DEM runs.
#include <gtest/gtest.h>

#include <cmath>

#include "service/closed_loop/trace.hpp"
#include "engine/drum/spec.hpp"
#include "model/reference_models.hpp"

namespace repose::service {
namespace {

model::MeasurementSet table4() {
  model::MeasurementColumns c;
  c.numeric_names = {"rpm", "mu_s", "mu_r", "aor_deg", "aor_sd_deg", "drum_length_m"};
  c.numeric = {{5, 10, 20, 30},          {0.8, 0.8, 0.8, 0.8},
               {0.35, 0.35, 0.35, 0.35}, {37.25, 37.94, 40.28, 42.71},
               {0.33, 1.40, 0.67, 0.91}, {0.18, 0.18, 0.18, 0.18}};
  return model::measurements_from_columns(c);
}

TEST(DiagnosisSimulate, EndWallFrictionOnATinyDrum) {
  SimulationPlan plan;
  plan.variable = "end_wall_mu_s";
  plan.plant_value = 0.4;
  plan.values = {0.0, 0.2, 0.4};
  plan.max_speeds = 1;
  engine::DrumSpec spec;
  ASSERT_TRUE(engine::preset_spec("tiny", &spec));
  spec.max_duration_s = 0.5;
  spec.steady_window_s = 0.3;
  spec.settle_max_s = 0.3;
  plan.spec = spec;
  plan.preset = "tiny-short";
  engine::RunControl control;
  control.threads = 2;
  const model::MeasurementSet set = table4();
  const SimulatedEffect e = simulate_effect(
      set, model::fixed_baseline(*model::reference_model("paper-table4")), plan, control);
  ASSERT_EQ(e.runs.size(), 3u);
  for (const auto& r : e.runs) {
    EXPECT_GT(r.n_particles, 50);
    EXPECT_GT(r.aor_deg, 10.0);
    EXPECT_LT(r.aor_deg, 80.0);
    // Froude similarity: the lowest measured speed, 5 rpm in the 0.14 m drum, in the 0.08 m one.
    EXPECT_NEAR(r.froude, model::froude_from_rpm(5.0, 0.14), 1e-12);
    EXPECT_NEAR(r.rpm, 5.0 * std::sqrt(0.14 / 0.08), 1e-9);
  }
  EXPECT_EQ(e.term.kind, model::TermKind::kRatio);
  EXPECT_TRUE(std::isfinite(e.coefficient));
  // The relative effect at the measured drum is the coefficient times mu_w / L = 0.4 / 0.18.
  EXPECT_NEAR(e.relative_effect, e.coefficient * 0.4 / 0.18, 1e-12);
  EXPECT_EQ(e.measured.figures.residuals_deg.size(), 4u);
  EXPECT_EQ(e.measured.model.form.terms.size(), 1u);
}

TEST(DiagnosisSimulate, RejectsWhatTheEngineCannotVary) {
  SimulationPlan plan;
  plan.variable = "humidity";
  EXPECT_THROW(simulate_effect(table4(), model::refit_baseline(), plan, {}), std::invalid_argument);
  plan.variable = "end_wall_mu_s";  // no column and no plant value
  EXPECT_THROW(simulate_effect(table4(), model::refit_baseline(), plan, {}), std::invalid_argument);
}

}  // namespace
}  // namespace repose::service
