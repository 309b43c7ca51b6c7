// What an integrating tool needs of the job routes beyond one job (issue 34 item 8), without
// sockets: a campaign label on jobs and sweeps and the listing filtered by it, cursor pages that
// do not shift as jobs and results arrive, and the Idempotency-Key that makes a retried post safe
// (also across a restart: the key lives in the SQLite file).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>
#include <string>

#include "api/job_routes.hpp"
#include "api/result_routes.hpp"
#include "api/sweep_routes.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

const std::string kJob = R"({"preset":"tiny","mu_s":0.5,"mu_r":0.1,"rpm":20})";

std::string job_with(double mu_s, const std::string& extra = {}) {
  return R"({"preset":"tiny","mu_r":0.1,"rpm":20,"mu_s":)" + std::to_string(mu_s) + extra + "}";
}

class JobCampaign : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_routes();
  }
  void add_routes() {
    add_job_routes(router_, *context_);
    add_sweep_routes(router_, *context_);
    add_result_routes(router_, *context_);
  }
  Response post_keyed(const std::string& target, const std::string& body, const std::string& key) {
    Request r;
    r.method = "POST";
    EXPECT_TRUE(parse_target(target, &r));
    r.body = body;
    r.idempotency_key = key;
    return router_.dispatch(r);
  }
  json body_of(const Response& r) { return json::parse(r.body); }
  std::vector<std::int64_t> ids_of(const json& list, const char* key) {
    std::vector<std::int64_t> out;
    for (const auto& item : list.at(key)) out.push_back(item.at("id").get<std::int64_t>());
    return out;
  }
};

TEST_F(JobCampaign, ALabelIsStoredReturnedAndFiltersTheListing) {
  const Response a = call("POST", "/v1/jobs", job_with(0.3, R"(,"label":"kiln-2027.q1")"));
  ASSERT_EQ(a.status, 202) << a.body;
  EXPECT_EQ(body_of(a).at("label"), "kiln-2027.q1");
  ASSERT_EQ(call("POST", "/v1/jobs", job_with(0.4)).status, 202);
  const Response sweep = call("POST", "/v1/sweeps",
                              R"({"preset":"tiny","label":"kiln-2027.q1",
                                  "grid":{"mu_s":[0.6,0.7],"mu_r":[0.1],"rpm":[20]}})");
  ASSERT_EQ(sweep.status, 202) << sweep.body;
  const json listed = body_of(call("GET", "/v1/jobs?label=kiln-2027.q1"));
  EXPECT_EQ(listed.at("total"), 3);  // the job and the sweep's two, not the unlabelled one
  for (const auto& job : listed.at("jobs")) EXPECT_EQ(job.at("label"), "kiln-2027.q1");
  const json one = body_of(call("GET", "/v1/jobs/" + std::to_string(body_of(a)["id"].get<int>())));
  EXPECT_EQ(one.at("label"), "kiln-2027.q1");
  const json unlabelled = body_of(call("GET", "/v1/jobs?label=other"));
  EXPECT_EQ(unlabelled.at("total"), 0);
  EXPECT_TRUE(body_of(call("GET", "/v1/jobs")).at("jobs")[2].at("label").is_null());
}

TEST_F(JobCampaign, ALabelOutsideItsRuleIsRefusedNamingTheField) {
  const Response spaced = call("POST", "/v1/jobs", job_with(0.3, R"(,"label":"kiln 2")"));
  EXPECT_EQ(spaced.status, 422);
  EXPECT_EQ(body_of(spaced)["error"]["field"], "label");
  EXPECT_NE(body_of(spaced)["error"]["message"].get<std::string>().find("1 to 64 characters"),
            std::string::npos);
  const Response long_one =
      call("POST", "/v1/jobs", job_with(0.3, R"(,"label":")" + std::string(65, 'a') + "\""));
  EXPECT_EQ(long_one.status, 422);
  const Response number = call("POST", "/v1/jobs", job_with(0.3, R"(,"label":7)"));
  EXPECT_EQ(number.status, 400);
  EXPECT_EQ(body_of(number)["error"]["field"], "label");
  EXPECT_EQ(call("GET", "/v1/jobs?label=a%20b").status, 422);
  EXPECT_EQ(store_->jobs().count({}), 0);
}

TEST_F(JobCampaign, CursorPagesOfJobsDoNotShiftAsJobsArrive) {
  for (int i = 0; i < 5; ++i) ASSERT_EQ(call("POST", "/v1/jobs", job_with(0.1 + 0.1 * i)).status, 202);
  const json first = body_of(call("GET", "/v1/jobs?limit=2"));
  EXPECT_EQ(ids_of(first, "jobs"), (std::vector<std::int64_t>{5, 4}));
  ASSERT_TRUE(first.at("next_cursor").is_string());
  // Two jobs arrive between the pages: an offset page would now repeat jobs 4 and 5.
  ASSERT_EQ(call("POST", "/v1/jobs", job_with(0.8)).status, 202);
  ASSERT_EQ(call("POST", "/v1/jobs", job_with(0.9)).status, 202);
  const std::string cursor = first["next_cursor"];
  const json second = body_of(call("GET", "/v1/jobs?limit=2&cursor=" + cursor));
  EXPECT_EQ(ids_of(second, "jobs"), (std::vector<std::int64_t>{3, 2}));
  const json last =
      body_of(call("GET", "/v1/jobs?limit=2&cursor=" + second["next_cursor"].get<std::string>()));
  EXPECT_EQ(ids_of(last, "jobs"), (std::vector<std::int64_t>{1}));
  EXPECT_TRUE(last.at("next_cursor").is_null());
  EXPECT_EQ(last.at("total"), 7);
  // offset still works; not together with a cursor; a cursor not answered is refused.
  EXPECT_EQ(ids_of(body_of(call("GET", "/v1/jobs?limit=1&offset=1")), "jobs"),
            (std::vector<std::int64_t>{6}));
  const Response both = call("GET", "/v1/jobs?offset=1&cursor=" + cursor);
  EXPECT_EQ(both.status, 400);
  EXPECT_EQ(body_of(both)["error"]["field"], "cursor");
  EXPECT_EQ(call("GET", "/v1/jobs?cursor=abc").status, 400);
  EXPECT_EQ(call("GET", "/v1/jobs?cursor=0").status, 400);
}

TEST_F(JobCampaign, CursorPagesOfResultsGoOnOldestFirst) {
  const std::string csv = "rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n10,0.5,0.1,30,1\n20,0.5,0.1,31,1\n"
                          "30,0.5,0.1,32,1\n";
  ASSERT_EQ(call("POST", "/v1/results/import?preset=quick", csv).status, 200);
  const json first = body_of(call("GET", "/v1/results?limit=2"));
  EXPECT_EQ(ids_of(first, "results"), (std::vector<std::int64_t>{1, 2}));
  ASSERT_TRUE(first.at("next_cursor").is_string());
  // Three more arrive between the pages; the next page goes on after result 2.
  ASSERT_EQ(call("POST", "/v1/results/import?preset=quick", csv).status, 200);
  const json next = body_of(
      call("GET", "/v1/results?limit=2&cursor=" + first.at("next_cursor").get<std::string>()));
  EXPECT_EQ(ids_of(next, "results"), (std::vector<std::int64_t>{3, 4}));
  const json last = body_of(
      call("GET", "/v1/results?limit=2&cursor=" + next.at("next_cursor").get<std::string>()));
  EXPECT_EQ(ids_of(last, "results"), (std::vector<std::int64_t>{5, 6}));
  EXPECT_TRUE(last.at("next_cursor").is_null());
  EXPECT_EQ(last.at("total"), 6);
  EXPECT_EQ(call("GET", "/v1/results?offset=2&cursor=2").status, 400);
}

TEST_F(JobCampaign, ARetriedPostWithItsKeyAnswersTheFirstJobEvenWithForce) {
  const std::string body = job_with(0.5, R"(,"force":true)");
  const Response first = post_keyed("/v1/jobs", body, "3f1c-retry-1");
  ASSERT_EQ(first.status, 202) << first.body;
  EXPECT_FALSE(body_of(first).at("replayed").get<bool>());
  const Response again = post_keyed("/v1/jobs", body, "3f1c-retry-1");
  EXPECT_EQ(again.status, 200) << again.body;
  EXPECT_EQ(body_of(again).at("id"), body_of(first).at("id"));
  EXPECT_TRUE(body_of(again).at("replayed").get<bool>());
  EXPECT_FALSE(body_of(again).at("created").get<bool>());
  EXPECT_EQ(store_->jobs().count({}), 1);  // force alone would have queued a second
  // Without a key, force queues again, as before.
  EXPECT_EQ(call("POST", "/v1/jobs", body).status, 202);
  EXPECT_EQ(store_->jobs().count({}), 2);
}

TEST_F(JobCampaign, AKeySentWithAnotherBodyIsRefusedAndQueuesNothing) {
  ASSERT_EQ(post_keyed("/v1/jobs", job_with(0.5), "k-1").status, 202);
  const Response other = post_keyed("/v1/jobs", job_with(0.6), "k-1");
  EXPECT_EQ(other.status, 422);
  EXPECT_EQ(body_of(other)["error"]["code"], "idempotency_key_reused");
  EXPECT_EQ(body_of(other)["error"]["field"], "Idempotency-Key");
  EXPECT_EQ(store_->jobs().count({}), 1);
  // A key is the post's own: the same key on a sweep is another key.
  EXPECT_EQ(post_keyed("/v1/sweeps",
                       R"({"preset":"tiny","grid":{"mu_s":[0.7],"mu_r":[0.1],"rpm":[20]}})", "k-1")
                .status,
            202);
  EXPECT_EQ(post_keyed("/v1/jobs", job_with(0.5), "").status, 400);
  EXPECT_EQ(post_keyed("/v1/jobs", job_with(0.5), "a b").status, 400);
  EXPECT_EQ(post_keyed("/v1/jobs", job_with(0.5), std::string(129, 'k')).status, 400);
}

TEST_F(JobCampaign, ARetriedSweepAnswersItsFirstSweepAndSurvivesARestart) {
  const std::string body =
      R"({"preset":"tiny","force":true,"grid":{"mu_s":[0.3,0.5],"mu_r":[0.1],"rpm":[20]}})";
  const Response first = post_keyed("/v1/sweeps", body, "sweep-A");
  ASSERT_EQ(first.status, 202) << first.body;
  // The server restarts: a new store on the same file, new routes.
  router_ = Router();
  context_.reset();
  store_ = std::make_unique<storage::Store>((dir_ / "t.db").string());
  context_ = std::make_unique<service::App>(service::App{*store_, models_, {}, "test-version"});
  add_routes();
  const Response again = post_keyed("/v1/sweeps", body, "sweep-A");
  EXPECT_EQ(again.status, 200) << again.body;
  EXPECT_EQ(body_of(again).at("id"), body_of(first).at("id"));
  EXPECT_TRUE(body_of(again).at("replayed").get<bool>());
  const json first_ids = body_of(first)["job_ids"];
  const json again_ids = body_of(again)["job_ids"];
  const std::set<std::int64_t> ids_first(first_ids.begin(), first_ids.end());
  const std::set<std::int64_t> ids_again(again_ids.begin(), again_ids.end());
  EXPECT_EQ(ids_first, ids_again);
  EXPECT_EQ(store_->sweeps().count(), 1);
  EXPECT_EQ(store_->jobs().count({}), 2);
  // The jobs post has keys of its own: this one is new there (its spec is one of the sweep's).
  const Response job_again = post_keyed("/v1/jobs", kJob, "sweep-A");
  EXPECT_EQ(job_again.status, 200);
  EXPECT_FALSE(body_of(job_again).at("replayed").get<bool>());
  EXPECT_FALSE(body_of(job_again).at("created").get<bool>());
}

TEST_F(JobCampaign, WaitSecondsOutsideItsRangeIsRefusedNamingIt) {
  ASSERT_EQ(call("POST", "/v1/jobs", kJob).status, 202);
  const Response too_long = call("GET", "/v1/jobs/1?wait_s=31");
  EXPECT_EQ(too_long.status, 422);
  EXPECT_EQ(body_of(too_long)["error"]["field"], "wait_s");
  EXPECT_EQ(call("GET", "/v1/jobs/1?wait_s=-1").status, 422);
  EXPECT_EQ(call("GET", "/v1/jobs/1?wait=3").status, 400);
  // Without a server to wait on, a handler's "not yet" is what the router passes on.
  const Response later = call("GET", "/v1/jobs/1?wait_s=5");
  EXPECT_TRUE(later.wait_until.has_value());
  EXPECT_EQ(call("GET", "/v1/jobs/1?wait_s=0").status, 200);  // no wait: the job as it stands
}

}  // namespace
}  // namespace repose::api
