// Job and sweep routes without sockets: what a dashboard or an integrator polls.
#include "api/job_routes.hpp"
#include "api/sweep_routes.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

class JobRoutes : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_job_routes(router_, *context_);
    add_sweep_routes(router_, *context_);
  }
  // Runs the oldest queued job to done with this AoR and wall time, as a worker would.
  void finish_next(double aor_deg, double wall_s) {
    const auto job = store_->jobs().claim_next();
    ASSERT_TRUE(job);
    storage::ResultRecord r;
    r.preset = job->preset;
    r.aor_mean_deg = aor_deg;
    r.wall_time_s = wall_s;
    r.engine_version = "test";
    r.contact_law = "test";
    store_->jobs().complete(job->id, r, {});
  }
};

TEST_F(JobRoutes, TheListCarriesEachJobsInputsAndResult) {
  ASSERT_EQ(call("POST", "/v1/jobs", R"({"preset":"tiny","mu_s":0.5,"mu_r":0.1,"rpm":20})").status,
            202);
  ASSERT_EQ(call("POST", "/v1/jobs", R"({"preset":"tiny","mu_s":0.7,"mu_r":0.2,"rpm":30})").status,
            202);
  finish_next(43.01, 5.0);
  const json list = json::parse(call("GET", "/v1/jobs").body);
  ASSERT_EQ(list.at("jobs").size(), 2u);
  const json& newest = list["jobs"][0];  // newest first: still queued
  EXPECT_DOUBLE_EQ(newest["inputs"]["mu_s"].get<double>(), 0.7);
  EXPECT_DOUBLE_EQ(newest["inputs"]["rpm"].get<double>(), 30.0);
  EXPECT_FALSE(newest.contains("result"));
  const json& done = list["jobs"][1];
  EXPECT_EQ(done["status"], "done");
  EXPECT_DOUBLE_EQ(done["inputs"]["mu_r"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(done["result"]["aor_mean_deg"].get<double>(), 43.01);
}

TEST_F(JobRoutes, ASweepReportsOverallProgressAndEta) {
  const Response posted =
      call("POST", "/v1/sweeps",
           R"({"preset":"tiny","grid":{"mu_s":[0.3,0.5],"mu_r":[0.1,0.2],"rpm":[20]}})");
  ASSERT_EQ(posted.status, 202) << posted.body;
  const std::string path =
      "/v1/sweeps/" + std::to_string(json::parse(posted.body)["id"].get<int>());
  json s = json::parse(call("GET", path).body);
  EXPECT_DOUBLE_EQ(s.at("progress").get<double>(), 0.0);
  EXPECT_TRUE(s.at("eta_s").is_null());  // nothing has run: no rate to go by
  finish_next(40.0, 20.0);
  const auto running = store_->jobs().claim_next();
  ASSERT_TRUE(running);
  store_->jobs().update_progress(running->id, {"rotate", 0.5, 10.0, 41.0, false});
  s = json::parse(call("GET", path).body);
  // (1 done + 0.5 of one running) of 4; 10 s for the running job, then 2 queued x 20 s on one
  // worker.
  EXPECT_DOUBLE_EQ(s.at("progress").get<double>(), 1.5 / 4.0);
  EXPECT_DOUBLE_EQ(s.at("eta_s").get<double>(), 10.0 + 2 * 20.0);
  context_->workers = 2;
  EXPECT_DOUBLE_EQ(json::parse(call("GET", path).body).at("eta_s").get<double>(), 10.0 + 20.0);
}

TEST_F(JobRoutes, ASweepOfListedPointsQueuesThemInOrderAndNamesABadOne) {
  const Response posted = call("POST", "/v1/sweeps",
                               R"({"preset":"tiny","points":[{"mu_s":0.3,"mu_r":0.1,"rpm":20},
                                   {"mu_s":0.7,"mu_r":0.25,"rpm":12.5}]})");
  ASSERT_EQ(posted.status, 202) << posted.body;
  const json created = json::parse(posted.body);
  EXPECT_EQ(created["kind"], "points");
  EXPECT_EQ(posted.location, "/v1/sweeps/" + std::to_string(created["id"].get<int>()));
  ASSERT_EQ(created["job_ids"].size(), 2u);
  const json second =
      json::parse(call("GET", "/v1/jobs/" + std::to_string(created["job_ids"][1].get<int>())).body);
  EXPECT_DOUBLE_EQ(second["spec"]["mu_s"].get<double>(), 0.7);
  EXPECT_DOUBLE_EQ(second["spec"]["rpm"].get<double>(), 12.5);
  // Posted again, the same points are the same jobs.
  const json again =
      json::parse(call("POST", "/v1/sweeps",
                       R"({"preset":"tiny","points":[{"mu_s":0.3,"mu_r":0.1,"rpm":20},
                                          {"mu_s":0.7,"mu_r":0.25,"rpm":12.5}]})")
                      .body);
  EXPECT_EQ(again["job_ids"], created["job_ids"]);
  const Response missing =
      call("POST", "/v1/sweeps", R"({"preset":"tiny","points":[{"mu_s":0.3,"mu_r":0.1}]})");
  EXPECT_EQ(missing.status, 400);
  EXPECT_EQ(json::parse(missing.body)["error"]["field"], "points[0].rpm");
  const Response both = call("POST", "/v1/sweeps",
                             R"({"preset":"tiny","design":"sobol","n":2,
                                 "points":[{"mu_s":0.3,"mu_r":0.1,"rpm":20}]})");
  EXPECT_EQ(both.status, 400);
}

TEST_F(JobRoutes, AJobAsksForAWarmStartWithABoolean) {
  const Response warm = call("POST", "/v1/jobs", R"({"preset":"tiny","warm_start":true})");
  ASSERT_EQ(warm.status, 202) << warm.body;
  EXPECT_EQ(warm.location, "/v1/jobs/1");  // issue 34 item 8: where the queued job is
  EXPECT_EQ(json::parse(warm.body)["warm_start"], true);
  EXPECT_TRUE(store_->jobs().get(1)->warm_start);
  EXPECT_FALSE(json::parse(warm.body)["spec"].contains("warm_start")) << "not a spec field";
  const Response cold = call("POST", "/v1/jobs", R"({"preset":"tiny","rpm":30})");
  EXPECT_EQ(json::parse(cold.body)["warm_start"], false);
  const Response bad = call("POST", "/v1/jobs", R"({"preset":"tiny","warm_start":"yes"})");
  EXPECT_EQ(bad.status, 400);
  EXPECT_EQ(json::parse(bad.body)["error"]["field"], "warm_start") << bad.body;
  finish_next(40.0, 1.0);
  const json done = json::parse(call("GET", "/v1/jobs/1").body);
  EXPECT_TRUE(done["result"]["warm_start_job_id"].is_null());
}

TEST_F(JobRoutes, AWarmSweepQueuesItsPointsAsAChain) {
  const Response posted =
      call("POST", "/v1/sweeps",
           R"({"preset":"tiny","warm_start":true,"grid":{"mu_s":[0.1,0.9,0.2],"mu_r":[0.1],
               "rpm":[20]}})");
  ASSERT_EQ(posted.status, 202) << posted.body;
  const json ids = json::parse(posted.body)["job_ids"];
  ASSERT_EQ(ids.size(), 3u);
  std::vector<double> mu_s;
  for (const json& id : ids) {
    const auto job = store_->jobs().get(id.get<std::int64_t>());
    ASSERT_TRUE(job);
    EXPECT_TRUE(job->warm_start);
    mu_s.push_back(json::parse(job->spec_json)["mu_s"].get<double>());
  }
  EXPECT_EQ(mu_s, (std::vector<double>{0.1, 0.2, 0.9}));
  const json sweep = json::parse(call("GET", "/v1/sweeps/1").body);
  EXPECT_EQ(sweep["request"]["warm_start"], true);
  const Response bad = call("POST", "/v1/sweeps",
                            R"({"preset":"tiny","warm_start":1,"grid":{"mu_s":[0.1],"mu_r":[0.1],
                                "rpm":[20]}})");
  EXPECT_EQ(bad.status, 400);
  EXPECT_EQ(json::parse(bad.body)["error"]["field"], "warm_start") << bad.body;
}

TEST_F(JobRoutes, TheSnapshotIsTheJobsLatestParticleState) {
  ASSERT_EQ(call("POST", "/v1/jobs", R"({"preset":"tiny"})").status, 202);
  const json none = json::parse(call("GET", "/v1/jobs/1/snapshot").body);
  EXPECT_TRUE(none["t_s"].is_null());
  EXPECT_EQ(none["n_particles"], 0);
  EXPECT_TRUE(none["particles"]["x_m"].empty());
  storage::JobSnapshot s;
  s.t_s = 2.5;
  s.drum_diameter_m = 0.08;
  s.x_m = {0.01f, -0.02f};
  s.z_m = {-0.03f, -0.035f};
  s.radius_m = {0.0015f, 0.002f};
  s.speed_m_s = {0.1f, 0.0f};
  store_->snapshots().put(1, s);
  const Response r = call("GET", "/v1/jobs/1/snapshot");
  ASSERT_EQ(r.status, 200);
  const json got = json::parse(r.body);
  EXPECT_EQ(got["job_id"], 1);
  EXPECT_EQ(got["status"], "queued");
  EXPECT_EQ(got["t_s"], 2.5);
  EXPECT_EQ(got["n_particles"], 2);
  // Floats with the fewest digits that read back to them: 0.01, not 0.009999999776.
  EXPECT_NE(r.body.find("\"x_m\":[0.01,-0.02]"), std::string::npos) << r.body;
  EXPECT_EQ(got["particles"]["speed_m_s"], json::array({0.1, 0.0}));
  EXPECT_EQ(call("GET", "/v1/jobs/9/snapshot").status, 404);
}

TEST_F(JobRoutes, TheSweepListIsNewestFirstWithEachSweepsStanding) {
  EXPECT_EQ(json::parse(call("GET", "/v1/sweeps").body),
            json::parse(R"({"sweeps":[],"total":0,"limit":20})"));
  for (const char* grid : {R"({"mu_s":[0.3],"mu_r":[0.1],"rpm":[20]})",
                           R"({"mu_s":[0.3,0.5],"mu_r":[0.1],"rpm":[20]})",
                           R"({"mu_s":[0.3,0.5,0.7],"mu_r":[0.1],"rpm":[20]})"}) {
    const Response r =
        call("POST", "/v1/sweeps", std::string(R"({"preset":"tiny","grid":)") + grid + "}");
    ASSERT_EQ(r.status, 202) << r.body;
  }
  finish_next(40.0, 10.0);  // the first sweep's job
  const json all = json::parse(call("GET", "/v1/sweeps").body);
  EXPECT_EQ(all.at("total"), 3);
  ASSERT_EQ(all.at("sweeps").size(), 3u);
  EXPECT_EQ(all["sweeps"][0].at("id"), 3);
  EXPECT_EQ(all["sweeps"][0].at("total"), 3);
  EXPECT_EQ(all["sweeps"][2].at("id"), 1);
  EXPECT_DOUBLE_EQ(all["sweeps"][2].at("progress").get<double>(), 1.0);
  EXPECT_EQ(all["sweeps"][2]["counts"].at("done"), 1);
  EXPECT_FALSE(all["sweeps"][0].contains("job_ids"));
  // Each item is what GET /v1/sweeps/{id} says, less the job ids and the request.
  json one = json::parse(call("GET", "/v1/sweeps/2").body);
  one.erase("job_ids");
  one.erase("request");
  EXPECT_EQ(all["sweeps"][1], one);
  const json newest = json::parse(call("GET", "/v1/sweeps?limit=1").body);
  ASSERT_EQ(newest.at("sweeps").size(), 1u);
  EXPECT_EQ(newest["sweeps"][0].at("id"), 3);
  EXPECT_EQ(newest.at("total"), 3);
  EXPECT_EQ(call("GET", "/v1/sweeps?limit=0").status, 422);
  EXPECT_EQ(call("GET", "/v1/sweeps?limit=" + std::to_string(kMaxSweepListSize + 1)).status, 422);
  EXPECT_EQ(call("GET", "/v1/sweeps?offset=1").status, 400);
}

}  // namespace
}  // namespace repose::api
