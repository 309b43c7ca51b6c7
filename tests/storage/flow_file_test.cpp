// Flow-state files: what is written reads back bit for bit; a damaged or foreign file is refused
// with a reason instead of handing the engine an inconsistent state. The flow store: a warm start
// gets the nearest readable flow of its own branch.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "storage/flow_file.hpp"
#include "storage/flow_store.hpp"

namespace repose::storage {
namespace {

engine::FlowState sample_flow(double mu_s = 0.8, double mu_r = 0.35, double rpm = 20) {
  engine::FlowState f;
  f.fill_key = "0123abcd";
  f.particle_density_kg_m3 = 634.5;
  f.mu_s = mu_s;
  f.mu_r = mu_r;
  f.rpm = rpm;
  f.rotation_time_s = 12.5;
  engine::DemState& s = f.dem;
  for (std::uint32_t i = 0; i < 3; ++i) {
    s.position_m.push_back({0.01 * i, -0.02, 0.03});
    s.velocity_m_s.push_back({0.1, 0.2 * i, -0.3});
    s.angular_velocity_rad_s.push_back({1.0, 2.0, 3.0 * i});
    s.force_n.push_back({0.0, 0.0, -1e-3 * i});
    s.torque_n_m.push_back({1e-6 * i, 0.0, 0.0});
    s.radius_m.push_back(1e-3 * (i + 1));
    s.id.push_back(2 - i);
    s.wall_springs.push_back({});
    s.wall_touch.push_back(static_cast<std::uint8_t>(i));
  }
  s.wall_springs[1][0].xi = {1e-6, 2e-6, 3e-6};
  s.pair_springs = {{0, 1, {{1e-7, 0, 0}, {0, 2e-7, 0}}}, {1, 2, {{0, 0, 3e-7}, {}}}};
  return f;
}

class FlowFileTest : public ::testing::Test {
 protected:
  std::filesystem::path dir_ =
      std::filesystem::temp_directory_path() / ("repose-flow-test-" + std::to_string(::getpid()));
  void TearDown() override { std::filesystem::remove_all(dir_); }
};

TEST_F(FlowFileTest, RoundTripsEveryField) {
  const engine::FlowState f = sample_flow();
  const std::string path = (dir_ / "sub" / "a.flow").string();
  ASSERT_TRUE(write_flow_state(path, f));
  std::string error;
  const auto back = read_flow_state(path, &error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->fill_key, f.fill_key);
  EXPECT_EQ(back->mu_r, f.mu_r);
  EXPECT_EQ(back->rotation_time_s, f.rotation_time_s);
  EXPECT_EQ(back->dem.id, f.dem.id);
  EXPECT_EQ(back->dem.wall_touch, f.dem.wall_touch);
  EXPECT_EQ(back->dem.force_n[2].z, f.dem.force_n[2].z);
  EXPECT_EQ(back->dem.torque_n_m[1].x, f.dem.torque_n_m[1].x);
  ASSERT_EQ(back->dem.pair_springs.size(), 2u);
  EXPECT_EQ(back->dem.pair_springs[1].j, 2u);
  EXPECT_EQ(back->dem.pair_springs[0].spring.xi_r.y, 2e-7);
  EXPECT_EQ(back->dem.wall_springs[1][0].xi.z, 3e-6);
  EXPECT_EQ(std::memcmp(back->dem.velocity_m_s.data(), f.dem.velocity_m_s.data(),
                        3 * sizeof(engine::Vec3)),
            0);
  for (const auto& entry : std::filesystem::directory_iterator(dir_ / "sub"))
    EXPECT_EQ(entry.path().filename(), "a.flow") << "no temporary file left";
}

TEST_F(FlowFileTest, RefusesTruncatedForeignAndInconsistentFiles) {
  const std::string path = (dir_ / "b.flow").string();
  ASSERT_TRUE(write_flow_state(path, sample_flow()));
  std::string error;
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 5);
  EXPECT_FALSE(read_flow_state(path, &error));
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;

  std::ofstream(path, std::ios::trunc) << "RPSBED02 not a flow";
  EXPECT_FALSE(read_flow_state(path, &error));
  EXPECT_NE(error.find("not a Repose flow-state file"), std::string::npos) << error;

  engine::FlowState bad = sample_flow();
  bad.dem.pair_springs = {{1, 0, {}}};
  ASSERT_TRUE(write_flow_state(path, bad));
  EXPECT_FALSE(read_flow_state(path, &error));
  EXPECT_NE(error.find("out of order"), std::string::npos) << error;

  EXPECT_FALSE(read_flow_state((dir_ / "missing.flow").string(), &error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}

TEST_F(FlowFileTest, HeaderReadsWithoutTheParticles) {
  const std::string path = (dir_ / "c.flow").string();
  ASSERT_TRUE(write_flow_state(path, sample_flow(0.4, 0.1, 12)));
  std::string error;
  const auto head = read_flow_header(path, &error);
  ASSERT_TRUE(head) << error;
  EXPECT_EQ(head->mu_s, 0.4);
  EXPECT_EQ(head->mu_r, 0.1);
  EXPECT_EQ(head->rpm, 12);
  EXPECT_EQ(head->fill_key, "0123abcd");
  EXPECT_TRUE(head->dem.position_m.empty());
}

TEST(FlowDistance, CountsSpeedInUnitsOf25Rpm) {
  EXPECT_DOUBLE_EQ(engine::flow_distance({0.8, 0.35, 20}, {0.8, 0.35, 45}), 1.0);
  EXPECT_DOUBLE_EQ(engine::flow_distance({0.1, 0.1, 5}, {0.4, 0.5, 5}), 0.5);
  EXPECT_DOUBLE_EQ(engine::flow_distance({0.1, 0.1, 5}, {0.1, 0.1, 5}), 0.0);
}

TEST_F(FlowFileTest, StoreFindsTheNearestFlowOfTheBranch) {
  const FlowStore store(dir_.string());
  EXPECT_FALSE(store.nearest("branch-a", {0.5, 0.5, 10})) << "an empty store has none";
  ASSERT_TRUE(store.store("branch-a", 3, sample_flow(0.2, 0.2, 10)));
  ASSERT_TRUE(store.store("branch-a", 4, sample_flow(0.9, 0.9, 30)));
  ASSERT_TRUE(store.store("branch-a", 5, sample_flow(0.6, 0.5, 12)));
  ASSERT_TRUE(store.store("branch-b", 6, sample_flow(0.5, 0.5, 10)));  // another branch
  auto found = store.nearest("branch-a", {0.5, 0.5, 10});
  ASSERT_TRUE(found);
  EXPECT_EQ(found->job_id, 5);
  EXPECT_DOUBLE_EQ(found->distance, engine::flow_distance({0.6, 0.5, 12}, {0.5, 0.5, 10}));
  EXPECT_EQ(found->flow.mu_s, 0.6);
  EXPECT_EQ(found->flow.dem.radius_m.size(), 3u) << "the whole state, not just its header";
  found = store.nearest("branch-a", {0.95, 0.9, 28});
  ASSERT_TRUE(found);
  EXPECT_EQ(found->job_id, 4);
  EXPECT_FALSE(store.nearest("branch-c", {0.5, 0.5, 10}));
}

TEST_F(FlowFileTest, StoreSkipsDamagedFilesAndBreaksTiesByEarliestJob) {
  const FlowStore store(dir_.string());
  ASSERT_TRUE(store.store("br", 8, sample_flow(0.5, 0.5, 10)));
  ASSERT_TRUE(store.store("br", 7, sample_flow(0.5, 0.5, 10)));
  ASSERT_TRUE(store.store("br", 9, sample_flow(0.3, 0.3, 10)));
  auto found = store.nearest("br", {0.5, 0.5, 10});
  ASSERT_TRUE(found);
  EXPECT_EQ(found->job_id, 7) << "equal distance: the earlier job";
  // Job 7's file loses its tail (its header still reads): the next nearest is taken instead.
  const auto seven = dir_ / "br" / "job-7.flow";
  std::filesystem::resize_file(seven, std::filesystem::file_size(seven) - 5);
  found = store.nearest("br", {0.5, 0.5, 10});
  ASSERT_TRUE(found);
  EXPECT_EQ(found->job_id, 8);
  // Files not named job-<id>.flow are not flows of the store.
  std::ofstream(dir_ / "br" / "notes.txt") << "x";
  std::filesystem::copy_file(dir_ / "br" / "job-9.flow", dir_ / "br" / "job-x.flow");
  std::filesystem::remove(dir_ / "br" / "job-8.flow");
  found = store.nearest("br", {0.5, 0.5, 10});
  ASSERT_TRUE(found);
  EXPECT_EQ(found->job_id, 9);
}

}  // namespace
}  // namespace repose::storage
