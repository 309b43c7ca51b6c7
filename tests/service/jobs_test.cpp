// The job queue's use cases (service/jobs.hpp) without HTTP: the cost check, queueing once,
// cancelling, and the typed errors the adapters map.
#include "service/jobs.hpp"

#include <gtest/gtest.h>

#include "engine/drum/time_step.hpp"
#include "service/error.hpp"
#include "tests/api/service_fixture.hpp"
#include "tests/service/refusal.hpp"

namespace repose::service {
namespace {

class Jobs : public api::ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    context_->hooks.job_queued = [this] { ++woken_; };
    context_->hooks.cancel_running = [this](std::int64_t id) { stopped_.push_back(id); };
  }
  static NewJob job(const std::string& hash) { return {"{}", "{}", hash, "tiny"}; }
  int woken_ = 0;
  std::vector<std::int64_t> stopped_;
};

TEST(CheckCost, RefusesOnlyASpecAboveTheLimitNamingItsDuration) {
  engine::DrumSpec spec;
  ASSERT_TRUE(engine::preset_spec("tiny", &spec));
  const double cost = engine::max_particle_steps(spec);
  EXPECT_NO_THROW(check_cost(spec, cost));  // at the limit: allowed
  const Error e = refusal([&] { check_cost(spec, cost / 2, "point 3: "); });
  EXPECT_EQ(e.kind(), ErrorKind::kTooCostly);
  EXPECT_EQ(e.field(), "point 3: duration_s");
  EXPECT_EQ(e.message().rfind("point 3: this run may cost up to", 0), 0u) << e.message();
}

TEST_F(Jobs, AnIdenticalJobIsQueuedOnceUnlessForcedAndOnlyANewOneWakesTheWorkers) {
  const Submitted first = submit_job(*context_, job("h"), false);
  EXPECT_TRUE(first.created);
  EXPECT_EQ(first.job.status, JobStatus::kQueued);
  const Submitted again = submit_job(*context_, job("h"), false);
  EXPECT_FALSE(again.created);
  EXPECT_EQ(again.job.id, first.job.id);
  EXPECT_EQ(woken_, 1);
  const Submitted forced = submit_job(*context_, job("h"), true);
  EXPECT_TRUE(forced.created);
  EXPECT_NE(forced.job.id, first.job.id);
  EXPECT_EQ(woken_, 2);
  EXPECT_EQ(list_jobs(*context_, JobStatus::kQueued, 10, 0).total, 2);
  EXPECT_EQ(list_jobs(*context_, JobStatus::kDone, 10, 0).total, 0);
  EXPECT_FALSE(find_job(*context_, 99));
}

TEST_F(Jobs, CancelStopsAQueuedJobAtOnceAsksARunningOneAndRefusesAFinishedOne) {
  EXPECT_EQ(refusal([&] { cancel_job(*context_, 7); }).kind(), ErrorKind::kNotFound);
  const std::int64_t queued = submit_job(*context_, job("a"), false).job.id;
  const Cancelled c = cancel_job(*context_, queued);
  EXPECT_FALSE(c.stopping);
  EXPECT_EQ(c.job.status, JobStatus::kCancelled);
  const Error e = refusal([&] { cancel_job(*context_, queued); });
  EXPECT_EQ(e.kind(), ErrorKind::kConflict);
  EXPECT_EQ(e.field(), "id");

  const std::int64_t running = submit_job(*context_, job("b"), false).job.id;
  ASSERT_TRUE(store_->jobs().claim_next());
  EXPECT_TRUE(cancel_job(*context_, running).stopping);
  EXPECT_EQ(stopped_, (std::vector<std::int64_t>{running}));
}

}  // namespace
}  // namespace repose::service
