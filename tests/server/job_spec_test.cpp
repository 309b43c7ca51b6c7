// A job runs the spec resolved at intake (its stored spec_json), not its request re-resolved
// against the presets at run time: both executors read it through job_spec_document (the Slurm
// executor writes it as spec.json), and the local executor's runner runs it.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "engine/drum/spec.hpp"
#include "server/engine_runner.hpp"
#include "server/executor/slurm_batch_job.hpp"
#include "server/executor/job_result.hpp"
#include "spec/spec_json.hpp"
#include "tests/engine/spec_perturbation.hpp"

namespace repose::server {
namespace {

using nlohmann::json;

using engine::spec_test::named_preset;

// A tiny job as intake stored it when tiny's values were others than today's (or overridden on
// the way): a short fixed-mode run at 27 rpm. Its request, re-resolved today, is plain tiny.
storage::JobRecord job_resolved_otherwise() {
  engine::DrumSpec then = named_preset("tiny");
  then.rpm = 27.0;
  then.mu_s = 0.41;
  then.mode = engine::AorMode::kFixed;
  then.duration_s = 0.2;
  then.stats_from_s = 0.1;
  then.settle_max_s = 0.05;
  storage::JobRecord job;
  job.id = 7;
  job.preset = "tiny";
  job.request_json = R"({"preset":"tiny"})";
  job.spec_json = spec::spec_to_json(then).dump();
  return job;
}

class JobSpec : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("repose_job_spec_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(JobSpec, TheStoredResolvedSpecIsWhatEachExecutorReads) {
  const storage::JobRecord job = job_resolved_otherwise();
  engine::DrumSpec read;
  ASSERT_FALSE(parse_job_spec(job, &read));
  EXPECT_EQ(read.rpm, 27.0);
  EXPECT_EQ(read.mu_s, 0.41);
  EXPECT_EQ(read.mode, engine::AorMode::kFixed);
  EXPECT_EQ(read.settle_max_s, 0.05);
  EXPECT_EQ(json::parse(job_spec_document(job)), json::parse(job.spec_json));
  // The Slurm executor's batch job runs `repose run spec.json`: that document.
  SlurmConfig config;
  config.workdir = dir_.string();
  config.repose_path = "/usr/bin/repose";
  std::string error;
  const std::string attempt = (dir_ / "attempt").string();
  ASSERT_TRUE(write_job_files(config, job, attempt, &error)) << error;
  std::ifstream in(std::filesystem::path(attempt) / "spec.json");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(json::parse(text.str()), json::parse(job.spec_json));
}

TEST_F(JobSpec, AJobWhosePresetIsGoneStillRunsItsSpec) {
  storage::JobRecord job = job_resolved_otherwise();
  job.preset = "retired";
  job.request_json = R"({"preset":"retired"})";
  engine::DrumSpec read;
  ASSERT_FALSE(parse_job_spec(job, &read));
  EXPECT_EQ(read.rpm, 27.0);
}

TEST_F(JobSpec, AStoredSpecLackingALaterFieldTakesItFromItsJobsPreset) {
  // Stored before spin_up_s existed: the field comes from the job row's preset (quick: 5 s).
  json stored = spec::spec_to_json(named_preset("quick"));
  stored["mu_s"] = 0.45;
  stored.erase("spin_up_s");
  storage::JobRecord job;
  job.preset = "quick";
  job.spec_json = stored.dump();
  engine::DrumSpec read;
  ASSERT_FALSE(parse_job_spec(job, &read));
  EXPECT_EQ(read.mu_s, 0.45);
  EXPECT_EQ(read.spin_up_s, 5.0);
  EXPECT_EQ(json::parse(job_spec_document(job))["preset"], "quick");
}

TEST_F(JobSpec, TheLocalRunnerRunsTheStoredSpec) {
  const storage::JobRecord job = job_resolved_otherwise();
  const JobRunner runner =
      make_engine_runner(1, "test", (dir_ / "beds").string(), (dir_ / "flows").string());
  const std::atomic<bool> cancel{false};
  const JobOutcome out = runner(job, cancel, [](const RunReport&) {});
  ASSERT_EQ(out.kind, JobOutcome::Kind::kDone) << out.error;
  EXPECT_EQ(out.result.rpm, 27.0);
  EXPECT_EQ(out.result.mu_s, 0.41);
  // Fixed mode over [stats_from_s, duration_s] of the stored spec; plain tiny is auto mode.
  EXPECT_EQ(out.result.steady_from_s, 0.1);
  EXPECT_EQ(out.result.steady_to_s, 0.2);
  EXPECT_EQ(out.result.spec_json, job.spec_json);
}

TEST(JobResult, RecordsTheSummaryOfTheRun) {
  const storage::JobRecord job = job_resolved_otherwise();
  engine::DrumSpec spec;
  ASSERT_FALSE(parse_job_spec(job, &spec));
  spec::RunSummary run;
  run.aor_mean_deg = 38.5;
  run.wall_time_s = 10.0;
  run.settle_wall_time_s = 2.5;
  run.engine_version = "9.9.9";
  run.warm_start_file = "/state/flows/branch-ab/job-12.flow";
  const storage::ResultRecord r = job_result(job, spec, run);
  EXPECT_EQ(r.aor_mean_deg, 38.5);
  EXPECT_EQ(r.wall_time_s, 12.5);  // rotation plus settling
  EXPECT_EQ(r.engine_version, "9.9.9");
  EXPECT_EQ(r.warm_start_job_id, std::optional<std::int64_t>(12));
  EXPECT_EQ(r.rpm, 27.0);
  EXPECT_EQ(r.preset, "tiny");
}

}  // namespace
}  // namespace repose::server
