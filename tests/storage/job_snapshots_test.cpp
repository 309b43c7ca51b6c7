// The jobs' particle snapshots (migration 6): one row per job, replaced by every newer state,
// read back exactly (float32), refused when its arrays differ in length, gone with its job.
#include "storage/job_snapshots.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "storage/store.hpp"

namespace repose::storage {
namespace {

class JobSnapshotsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("repose_snapshots_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    store_ = std::make_unique<Store>((dir_ / "t.db").string());
    job_ = store_->jobs().insert({"{}", "{}", "h", "tiny"}, false).job.id;
  }
  void TearDown() override {
    store_.reset();
    std::filesystem::remove_all(dir_);
  }

  static JobSnapshot snapshot(double t_s, std::size_t n) {
    JobSnapshot s;
    s.t_s = t_s;
    s.drum_diameter_m = 0.08;
    for (std::size_t i = 0; i < n; ++i) {
      s.x_m.push_back(0.001f * static_cast<float>(i));
      s.z_m.push_back(-0.03f + 0.0001f * static_cast<float>(i));
      s.radius_m.push_back(0.0015f);
      s.speed_m_s.push_back(0.01f * static_cast<float>(i % 7));
    }
    return s;
  }

  std::filesystem::path dir_;
  std::unique_ptr<Store> store_;
  std::int64_t job_ = 0;
};

TEST_F(JobSnapshotsTest, KeepsOnlyTheLatestStateOfAJob) {
  EXPECT_FALSE(store_->snapshots().latest(job_).has_value());
  store_->snapshots().put(job_, snapshot(1.0, 300));
  const JobSnapshot second = snapshot(2.0, 250);
  store_->snapshots().put(job_, second);
  const auto got = store_->snapshots().latest(job_);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->t_s, 2.0);
  EXPECT_EQ(got->drum_diameter_m, 0.08);
  EXPECT_EQ(got->x_m, second.x_m);
  EXPECT_EQ(got->z_m, second.z_m);
  EXPECT_EQ(got->radius_m, second.radius_m);
  EXPECT_EQ(got->speed_m_s, second.speed_m_s);
  Connection c((dir_ / "t.db").string());
  Statement rows(c.handle(), "SELECT COUNT(*) FROM job_snapshots");
  ASSERT_TRUE(rows.step());
  EXPECT_EQ(rows.column_int(0), 1);
}

TEST_F(JobSnapshotsTest, RefusesArraysOfDifferentLengths) {
  JobSnapshot bad = snapshot(1.0, 10);
  bad.speed_m_s.pop_back();
  EXPECT_THROW(store_->snapshots().put(job_, bad), std::invalid_argument);
  EXPECT_FALSE(store_->snapshots().latest(job_).has_value());
}

TEST_F(JobSnapshotsTest, BelongsToAnExistingJob) {
  EXPECT_THROW(store_->snapshots().put(job_ + 100, snapshot(1.0, 3)), StorageError);
}

}  // namespace
}  // namespace repose::storage
