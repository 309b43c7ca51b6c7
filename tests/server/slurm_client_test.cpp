// What the Slurm executor reads: the Slurm commands' output (as Slurm 22.05 prints it), the run
// directory's files (written as `repose run --out` writes them), and external commands run
// through subprocess.hpp (exit codes, output, timeouts, no blocked signals).
#include <gtest/gtest.h>
#include <pthread.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "server/executor/run_dir.hpp"
#include "server/executor/slurm_client.hpp"
#include "server/executor/slurm_executor.hpp"
#include "server/executor/subprocess.hpp"

namespace repose::server {
namespace {

TEST(SlurmParse, SqueueLinesByJobId) {
  const auto jobs = parse_squeue(
      "17|RUNNING|None|/shared/repose/job-3/attempt-0\n"
      "18|PENDING|Resources|/shared/repose/job-4/attempt-1\n"
      "\n19|COMPLETING|None|\n");
  ASSERT_EQ(jobs.size(), 3u);
  EXPECT_EQ(jobs.at("17").state, "RUNNING");
  EXPECT_EQ(jobs.at("17").work_dir, "/shared/repose/job-3/attempt-0");
  EXPECT_EQ(jobs.at("18").reason, "Resources");
  EXPECT_EQ(jobs.at("19").state, "COMPLETING");
  EXPECT_TRUE(parse_squeue("").empty());
}

TEST(SlurmParse, ScontrolOneLineJob) {
  const auto s = parse_scontrol_job(
      "JobId=12 JobName=repose-job-5 UserId=root(0) JobState=CANCELLED Reason=None "
      "Dependency=(null) Requeue=1 Restarts=0 ExitCode=0:15 RunTime=00:00:03 "
      "WorkDir=/shared/repose/job-5/attempt-0 StdOut=/shared/repose/job-5/attempt-0/slurm-12.out");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->state, "CANCELLED");
  EXPECT_EQ(s->reason, "None");
  EXPECT_EQ(s->exit_code, "0:15");
  EXPECT_EQ(s->work_dir, "/shared/repose/job-5/attempt-0");
  EXPECT_FALSE(parse_scontrol_job("slurm_load_jobs error: Invalid job id specified"));
}

TEST(SlurmParse, SacctFirstLineAndBaseStates) {
  const auto s = parse_sacct("CANCELLED by 0|0:15|None|/w/job-1/attempt-0\n");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->state, "CANCELLED");
  EXPECT_EQ(s->exit_code, "0:15");
  EXPECT_FALSE(parse_sacct(""));
  for (const char* final_state : {"COMPLETED", "FAILED", "CANCELLED by 1000", "TIMEOUT",
                                  "OUT_OF_MEMORY", "NODE_FAIL", "BOOT_FAIL", "PREEMPTED"}) {
    EXPECT_TRUE(slurm_state_is_final(final_state)) << final_state;
  }
  for (const char* live : {"PENDING", "RUNNING", "COMPLETING", "CONFIGURING", "REQUEUED", ""}) {
    EXPECT_FALSE(slurm_state_is_final(live)) << live;
  }
}

TEST(SlurmParse, TimeLimitsPerPreset) {
  std::map<std::string, std::string> limits;
  std::string error;
  ASSERT_TRUE(parse_time_limits("tiny=00:30:00,paper=3-00:00:00", &limits, &error)) << error;
  EXPECT_EQ(limits.at("tiny"), "00:30:00");
  EXPECT_EQ(limits.at("paper"), "3-00:00:00");
  EXPECT_EQ(limits.count("quick"), 0u);
  EXPECT_FALSE(parse_time_limits("huge=1:00:00", &limits, &error));
  EXPECT_NE(error.find("huge"), std::string::npos);
  EXPECT_FALSE(parse_time_limits("tiny", &limits, &error));
  EXPECT_TRUE(parse_time_limits("", &limits, &error));
  EXPECT_TRUE(limits.empty());
}

class RunDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (std::filesystem::temp_directory_path() /
            ("repose_run_dir_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name()))
               .string();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string dir_;
};

TEST_F(RunDirTest, ProgressAndSeriesRoundTripExactly) {
  EXPECT_FALSE(run_dir::read_progress(dir_));
  EXPECT_FALSE(run_dir::read_series(dir_));
  engine::RunProgress p;
  p.phase = "rotate";
  p.fraction = 0.25;
  p.eta_s = 12.5;
  p.current_aor_deg = 38.123456789012345;
  p.steady = true;
  p.particle_steps_per_s = 1.5e7;
  ASSERT_TRUE(run_dir::write_progress(dir_, p));
  const auto r = run_dir::read_progress(dir_);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->progress.phase, "rotate");
  EXPECT_EQ(r->progress.fraction, 0.25);
  EXPECT_EQ(r->progress.eta_s, 12.5);
  EXPECT_EQ(r->progress.current_aor_deg, p.current_aor_deg);
  EXPECT_TRUE(r->progress.steady);
  EXPECT_EQ(r->particle_steps_per_s, 1.5e7);
  const std::vector<double> t = {0.1, 0.2, 0.30000000000000004};
  const std::vector<double> aor = {1.0 / 3.0, 40.000000000000007, -2.5e-300};
  ASSERT_TRUE(run_dir::write_series(dir_, t, aor));
  const auto s = run_dir::read_series(dir_);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->t_s, t);  // 17 significant digits: the doubles come back bit for bit
  EXPECT_EQ(s->aor_deg, aor);
  // No temporary file is left beside them.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 2);
}

TEST_F(RunDirTest, HalfWrittenOrForeignFilesAreNotRead) {
  std::ofstream(std::filesystem::path(dir_) / run_dir::kProgressFile) << "{\"phase\": \"rot";
  std::ofstream(std::filesystem::path(dir_) / run_dir::kSeriesFile) << "time,aor\n0.1,3\n";
  std::ofstream(std::filesystem::path(dir_) / run_dir::kResultFile) << "[1,2]";
  EXPECT_FALSE(run_dir::read_progress(dir_));
  EXPECT_FALSE(run_dir::read_series(dir_));
  EXPECT_FALSE(run_dir::read_result(dir_));
}

TEST(Subprocess, OutputExitCodeAndTimeout) {
  using namespace std::chrono_literals;
  auto r = run_command({"sh", "-c", "echo out; echo err >&2; exit 3"}, 10s);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out, "out\n");
  EXPECT_EQ(r.err, "err\n");
  // The daemon blocks SIGTERM/SIGINT in every thread; its children must not inherit that.
  sigset_t term, old;
  sigemptyset(&term);
  sigaddset(&term, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &term, &old);
  r = run_command({"sh", "-c", "grep SigBlk /proc/self/status"}, 10s);
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.out, "SigBlk:\t0000000000000000\n");
  const auto t0 = std::chrono::steady_clock::now();
  r = run_command({"sleep", "30"}, 200ms);
  EXPECT_EQ(r.exit_code, -1);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
  EXPECT_NE(r.err.find("timed out"), std::string::npos);
  r = run_command({"/nonexistent/repose-test-command"}, 1s);
  EXPECT_EQ(r.exit_code, -1);
  EXPECT_FALSE(r.err.empty());
}

}  // namespace
}  // namespace repose::server
