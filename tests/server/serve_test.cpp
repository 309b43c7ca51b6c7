// Tests against the real `repose serve` binary (serve_fixture.hpp): a job's trip from post to
// done, many concurrent posts, and the process killed, stopped or asked to cancel mid-run.
#include "serve_fixture.hpp"

namespace repose::testing {
namespace {

TEST_F(ServeTest, TinyJobPostPollDoneWithSeries) {
  start();
  const auto posted = call("POST", "/v1/jobs", tiny_job());
  ASSERT_EQ(posted.status, 202) << posted.body;
  const auto id = json::parse(posted.body).at("id").get<std::int64_t>();
  EXPECT_EQ(json::parse(posted.body).at("status"), "queued");
  const json done = wait_job(id, "done");
  ASSERT_EQ(done.at("status"), "done") << done.dump();
  const json result = done.at("result");
  const double aor = result.at("aor_mean_deg");
  EXPECT_GT(aor, 0.0);
  EXPECT_LT(aor, 90.0);
  EXPECT_GE(result.at("aor_std_deg").get<double>(), 0.0);
  EXPECT_TRUE(result.contains("steady_from_s"));
  EXPECT_EQ(done.at("progress"), 1.0);

  const json series = get_json("/v1/jobs/" + std::to_string(id) + "/series");
  ASSERT_FALSE(series.at("t_s").empty());
  EXPECT_EQ(series.at("t_s").size(), series.at("aor_deg").size());
  const auto csv =
      call("GET", "/v1/jobs/" + std::to_string(id) + "/series", "", {{"Accept", "text/csv"}});
  EXPECT_EQ(csv.headers.at("content-type"), "text/csv");
  EXPECT_EQ(csv.body.rfind("t_s,aor_deg\n", 0), 0u);

  // The same spec again is the same job; with force it is a new one.
  const auto again = call("POST", "/v1/jobs", tiny_job());
  EXPECT_EQ(again.status, 200);
  EXPECT_EQ(json::parse(again.body).at("id"), id);
  json forced = short_tiny(0.5, 0.1, 20);
  forced["force"] = true;
  const auto third = call("POST", "/v1/jobs", forced.dump());
  EXPECT_EQ(third.status, 202);
  EXPECT_NE(json::parse(third.body).at("id"), id);

  const json results = get_json("/v1/results?preset=tiny");
  ASSERT_EQ(results.at("results").size(), 1u);
  EXPECT_EQ(results["results"][0]["job_id"], id);
  EXPECT_FALSE(results["results"][0]["engine_version"].get<std::string>().empty());
  EXPECT_FALSE(results["results"][0]["contact_law"].get<std::string>().empty());
}

TEST_F(ServeTest, FiftyConcurrentPostsGiveFiftyDurableJobs) {
  start();
  std::vector<std::thread> threads;
  std::mutex m;
  std::set<std::int64_t> ids;
  std::atomic<int> accepted{0};
  for (int i = 0; i < 50; ++i) {
    threads.emplace_back([&, i] {
      const auto r = call("POST", "/v1/jobs", tiny_job(0.1 + 0.01 * i, 0.1, 10 + i * 0.1));
      if (r.status == 202) {
        ++accepted;
        std::lock_guard lock(m);
        ids.insert(json::parse(r.body).at("id").get<std::int64_t>());
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(accepted.load(), 50);
  EXPECT_EQ(ids.size(), 50u);
  // Durable: a hard kill right after the answers loses none of them.
  server_->kill_hard();
  EXPECT_EQ(count_rows("SELECT COUNT(*) FROM jobs"), 50);
  start();
  EXPECT_EQ(get_json("/v1/jobs?limit=1000").at("total"), 50);
}

TEST_F(ServeTest, KillNineDuringARunningJobThenRestartCompletesIt) {
  start();
  const auto posted = call("POST", "/v1/jobs", long_tiny(0.6, 0.2, 25).dump());
  const auto id = json::parse(posted.body).at("id").get<std::int64_t>();
  ASSERT_EQ(wait_job(id, "running").at("status"), "running");
  const json job = poll_job(
      id, [](const json& j) { return j.at("phase") == "rotate" || j.at("status") != "running"; });
  ASSERT_EQ(job.at("phase"), "rotate") << job.dump();
  ASSERT_EQ(job.at("status"), "running") << job.dump();
  server_->kill_hard();
  start();
  EXPECT_NE(server_->log().find("1 interrupted jobs queued again"), std::string::npos)
      << server_->log();
  const json done = wait_job(id, "done");
  ASSERT_EQ(done.at("status"), "done") << done.dump();
  EXPECT_EQ(done.at("attempts"), 1);
  EXPECT_EQ(count_rows("SELECT COUNT(*) FROM jobs"), 1);
  EXPECT_EQ(count_rows("SELECT COUNT(*) FROM results WHERE job_id = " + std::to_string(id)), 1);
  const json series = get_json("/v1/jobs/" + std::to_string(id) + "/series");
  // One run's series, not two interleaved: strictly increasing times.
  const auto& t = series.at("t_s");
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_GT(t[i].get<double>(), t[i - 1].get<double>());
}

TEST_F(ServeTest, SigtermRequeuesTheRunningJobAndExitsZero) {
  start();
  const auto posted = call("POST", "/v1/jobs", long_tiny(0.7, 0.3, 15).dump());
  const auto id = json::parse(posted.body).at("id").get<std::int64_t>();
  ASSERT_EQ(wait_job(id, "running").at("status"), "running");
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(server_->stop(SIGTERM), 0);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
  EXPECT_EQ(count_rows("SELECT COUNT(*) FROM jobs WHERE status = 'queued' AND attempts = 0"), 1);
  start();
  EXPECT_EQ(wait_job(id, "done").at("status"), "done");
}

TEST_F(ServeTest, CancelStopsARunningJobWithinOneSecond) {
  start();
  const auto posted = call("POST", "/v1/jobs", R"({"preset":"quick","mu_s":0.5,"mu_r":0.1})");
  const auto id = json::parse(posted.body).at("id").get<std::int64_t>();
  ASSERT_EQ(wait_job(id, "running").at("status"), "running");
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(call("DELETE", "/v1/jobs/" + std::to_string(id)).status, 202);
  const json job = wait_job(id, "cancelled", 5s);
  EXPECT_EQ(job.at("status"), "cancelled");
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 1500ms);
}

}  // namespace
}  // namespace repose::testing
