// DELETE /v1/sweeps/{id} without sockets: queued jobs cancelled at once, running ones asked to
// stop through the cancel_running hook, finished ones left alone, and a 404 for an unknown sweep.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <vector>

#include "api/job_routes.hpp"
#include "api/sweep_routes.hpp"
#include "tests/api/error_body.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

class SweepCancel : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    context_->hooks.cancel_running = [this](std::int64_t id) { stopped_.push_back(id); };
    add_job_routes(router_, *context_);
    add_sweep_routes(router_, *context_);
  }
  std::vector<std::int64_t> stopped_;
};

TEST_F(SweepCancel, CancelsQueuedStopsRunningAndLeavesFinishedJobs) {
  const Response posted =
      call("POST", "/v1/sweeps",
           R"({"preset":"tiny","grid":{"mu_s":[0.3,0.5],"mu_r":[0.1,0.2],"rpm":[20]}})");
  ASSERT_EQ(posted.status, 202) << posted.body;
  const json created = json::parse(posted.body);
  const std::string path = "/v1/sweeps/" + std::to_string(created["id"].get<int>());
  // One job done, one running, two queued.
  const auto first = store_->jobs().claim_next();
  ASSERT_TRUE(first);
  storage::ResultRecord r;
  r.preset = first->preset;
  r.aor_mean_deg = 40.0;
  r.engine_version = "test";
  r.contact_law = "test";
  store_->jobs().complete(first->id, r, {});
  const auto running = store_->jobs().claim_next();
  ASSERT_TRUE(running);

  const Response del = call("DELETE", path);
  ASSERT_EQ(del.status, 202) << del.body;  // one is still stopping
  const json out = json::parse(del.body);
  EXPECT_EQ(out["cancelled"], 2);
  EXPECT_EQ(out["stopping"], 1);
  EXPECT_EQ(out["finished"], 1);
  EXPECT_EQ(out["counts"]["cancelled"], 2);
  EXPECT_EQ(out["counts"]["done"], 1);
  EXPECT_EQ(stopped_, std::vector<std::int64_t>{running->id});
  EXPECT_TRUE(store_->jobs().cancel_requested(running->id));
  EXPECT_FALSE(store_->jobs().claim_next());  // nothing of the sweep is left to run

  // Again, once the running job has stopped: nothing left to do, 200.
  store_->jobs().mark_cancelled(running->id, {});
  const Response again = call("DELETE", path);
  ASSERT_EQ(again.status, 200) << again.body;
  EXPECT_EQ(json::parse(again.body)["finished"], 4);
  EXPECT_EQ(json::parse(again.body)["counts"]["cancelled"], 3);
}

TEST_F(SweepCancel, AnUnknownSweepIs404) {
  const Response r = call("DELETE", "/v1/sweeps/99");
  EXPECT_EQ(r.status, 404);
  EXPECT_EQ(error_of(r)["code"], "not_found");
  EXPECT_EQ(error_of(r)["field"], "id");
}

}  // namespace
}  // namespace repose::api
