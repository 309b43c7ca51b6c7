// The sweep use cases (service/sweeps.hpp) without HTTP: the points, their order, the size
// limit, and a sweep's standing and cancelling.
#include "service/sweeps.hpp"

#include <gtest/gtest.h>

#include "service/error.hpp"
#include "service/sweep_order.hpp"
#include "tests/api/service_fixture.hpp"
#include "tests/service/refusal.hpp"

namespace repose::service {
namespace {

TEST(BranchOrder, ChainsEachPointToTheNearestNotYetTaken) {
  // On a line in mu_s: from the first point, always the nearest remaining one.
  const std::vector<engine::FlowPoint> line = {
      {0.5, 0.1, 20}, {0.1, 0.1, 20}, {0.6, 0.1, 20}, {0.9, 0.1, 20}, {0.45, 0.1, 20}};
  EXPECT_EQ(branch_order(line), (std::vector<std::size_t>{0, 4, 2, 3, 1}));
  // Speed counts in units of 25 rpm: 5 rpm away (0.2) is nearer than 0.3 in mu_r.
  const std::vector<engine::FlowPoint> mixed = {{0.5, 0.5, 20}, {0.5, 0.8, 20}, {0.5, 0.5, 25}};
  EXPECT_EQ(branch_order(mixed), (std::vector<std::size_t>{0, 2, 1}));
  EXPECT_TRUE(branch_order({}).empty());
  // Cold sweeps keep the given order.
  EXPECT_EQ(queue_order(line, false), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(queue_order(line, true), branch_order(line));
}

TEST(SweepPoints, AGridIsEveryCombinationRpmOutermostAndAtMostTheLimit) {
  const auto points = grid_points({0.1, 0.2}, {0.3}, {5, 10});
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0].mu_s, 0.1);
  EXPECT_EQ(points[1].mu_s, 0.2);
  EXPECT_EQ(points[2].rpm, 10.0);
  EXPECT_EQ(points[3].mu_r, 0.3);
  const std::vector<double> many(45, 0.5);  // 45^2 = 2025 > 2000
  EXPECT_EQ(kind_of([&] { grid_points(many, many, {1.0}); }), ErrorKind::kOutOfRange);
  EXPECT_NO_THROW(check_sweep_size(2000, "points"));
  EXPECT_EQ(kind_of([] { check_sweep_size(2001, "points"); }), ErrorKind::kOutOfRange);
}

class Sweeps : public api::ServiceFixture {
 protected:
  static NewJob job(const std::string& hash) { return {"{}", "{}", hash, "tiny"}; }
  void finish_next(double wall_s) {
    const auto j = store_->jobs().claim_next();
    ASSERT_TRUE(j);
    storage::ResultRecord r;
    r.preset = j->preset;
    r.aor_mean_deg = 30.0;
    r.wall_time_s = wall_s;
    r.engine_version = "test";
    r.contact_law = "test";
    store_->jobs().complete(j->id, r, {});
  }
};

TEST_F(Sweeps, DesignsDrawOverTheBoxAndRefuseAnInvertedBoxOrAnUnknownKind) {
  model::DesignBox box;
  box.mu_s_lo = 2.0;  // above mu_s_hi = 1
  EXPECT_EQ(kind_of([&] { check_box(box); }), ErrorKind::kOutOfRange);
  model::DesignBox ok;
  ok.rpm_lo = 10;
  ok.rpm_hi = 12;
  App& app = *context_;
  const auto lhs = design_points(app, "lhs", 16, 1, ok, "tiny");
  ASSERT_EQ(lhs.size(), 16u);
  for (const auto& p : lhs) {
    EXPECT_GE(p.rpm, 10.0 - 1e-9);
    EXPECT_LE(p.rpm, 12.0 + 1e-9);
  }
  EXPECT_EQ(design_points(app, "paper-grid", 0, 0, ok, "tiny").size(), 4u * 20u * 20u);
  EXPECT_EQ(kind_of([&] { design_points(app, "halton", 4, 1, ok, "tiny"); }),
            ErrorKind::kOutOfRange);
}

TEST_F(Sweeps, TheEtaIsTheQueuedJobsAtTheMeanRunTimeSpreadOverTheWorkers) {
  context_->workers = 2;
  const SweepRecord s =
      create_sweep(*context_, "grid", "{}", {job("a"), job("b"), job("c")}, false);
  SweepStanding before = get_sweep(*context_, s.id);
  EXPECT_EQ(before.total, 3);
  EXPECT_EQ(before.counts[JobStatus::kQueued], 3);
  EXPECT_DOUBLE_EQ(before.progress, 0.0);
  EXPECT_FALSE(before.eta_s);  // no run has finished: no mean to go by
  finish_next(10.0);
  const SweepStanding after = get_sweep(*context_, s.id);
  EXPECT_NEAR(after.progress, 1.0 / 3.0, 1e-12);
  ASSERT_TRUE(after.eta_s);
  EXPECT_DOUBLE_EQ(*after.eta_s, 10.0);  // two queued, two workers: one round of 10 s
  EXPECT_EQ(list_sweeps(*context_, 10).total, 1);
}

TEST_F(Sweeps, CancellingASweepCancelsItsQueuedJobsAndLeavesFinishedOnes) {
  EXPECT_EQ(kind_of([&] { cancel_sweep(*context_, 5); }), ErrorKind::kNotFound);
  EXPECT_EQ(kind_of([&] { get_sweep(*context_, 5); }), ErrorKind::kNotFound);
  const SweepRecord s = create_sweep(*context_, "points", "{}", {job("a"), job("b")}, false);
  finish_next(1.0);
  const SweepCancelled c = cancel_sweep(*context_, s.id);
  EXPECT_EQ(c.cancelled, 1);
  EXPECT_EQ(c.finished, 1);
  EXPECT_EQ(c.stopping, 0);
  EXPECT_EQ(c.counts.at(JobStatus::kCancelled), 1);
  EXPECT_EQ(c.counts.at(JobStatus::kDone), 1);
}

}  // namespace
}  // namespace repose::service
