// The run-result document: what `repose run` writes as result.json is what the Slurm executor
// reads back (one table of keys for both), and the local executor's summary of the same engine
// result is equal to it.
#include <gtest/gtest.h>

#include "engine/drum/spec.hpp"
#include "spec/run_result.hpp"
#include "tests/engine/spec_perturbation.hpp"

namespace repose::spec {
namespace {

engine::DrumResult finished_run() {
  engine::DrumResult r;
  r.aor.mean_deg = 41.25;
  r.aor.std_deg = 0.75;
  r.aor.sem_deg = 0.125;
  r.aor.from_s = 7.5;
  r.aor.to_s = 19.5;
  r.aor.steady = true;
  r.n_particles = 3907;
  r.wall_time_s = 120.5;
  r.settle_wall_time_s = 14.25;
  r.particle_steps_per_s = 2.5e6;
  return r;
}

TEST(RunResult, WhatIsWrittenIsReadBack) {
  const engine::DrumSpec spec = engine::spec_test::named_preset("tiny");
  engine::FlowState flow;
  flow.mu_s = 0.5;
  const nlohmann::json doc =
      run_result_to_json(spec, finished_run(), &flow, "/work/flows/branch-x/job-12.flow");
  const std::optional<RunSummary> read = run_summary_from_json(doc);
  ASSERT_TRUE(read);
  EXPECT_EQ(read->status, engine::RunStatus::kDone);
  EXPECT_EQ(read->aor_mean_deg, 41.25);
  EXPECT_EQ(read->aor_std_deg, 0.75);
  EXPECT_EQ(read->aor_sd_deg, 0.125);
  EXPECT_EQ(read->steady_from_s, 7.5);
  EXPECT_EQ(read->steady_to_s, 19.5);
  EXPECT_TRUE(read->steady);
  EXPECT_EQ(read->n_particles, 3907);
  EXPECT_EQ(read->wall_time_s, 120.5);
  EXPECT_EQ(read->settle_wall_time_s, 14.25);
  EXPECT_EQ(read->particle_steps_per_s, 2.5e6);
  EXPECT_EQ(read->warm_start_file, "/work/flows/branch-x/job-12.flow");
  EXPECT_EQ(doc["warm_start"]["mu_s"], 0.5);
  // The local executor's summary of the same result holds the same numbers.
  const RunSummary local = run_summary(finished_run());
  EXPECT_EQ(local.aor_mean_deg, read->aor_mean_deg);
  EXPECT_EQ(local.engine_version, read->engine_version);
  EXPECT_TRUE(local.warm_start_file.empty());
}

TEST(RunResult, AFailedRunKeepsItsStatusAndReason) {
  engine::DrumResult r;
  r.status = engine::RunStatus::kUnstable;
  r.error = "the AoR statistics are not finite";
  const auto read =
      run_summary_from_json(run_result_to_json(engine::spec_test::named_preset("tiny"), r));
  ASSERT_TRUE(read);
  EXPECT_EQ(read->status, engine::RunStatus::kUnstable);
  EXPECT_EQ(read->error, "the AoR statistics are not finite");
  EXPECT_FALSE(run_summary_from_json(nlohmann::json{{"status", "exploded"}}));
  EXPECT_FALSE(run_summary_from_json(nlohmann::json::array()));
}

}  // namespace
}  // namespace repose::spec
