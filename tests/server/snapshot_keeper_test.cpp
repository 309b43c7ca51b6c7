// SnapshotKeeper: the engine's particle state copied into the cross-section's float arrays, one
// handed out per simulated second, the newest kept for the end of the run.
#include "server/snapshot_keeper.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace repose::server {
namespace {

struct Particles {
  std::vector<engine::Vec3> x, v, w;
  std::vector<double> r;
  engine::ParticleSnapshot at(double t_s) const {
    engine::ParticleSnapshot s;
    s.time_s = t_s;
    s.position_m = &x;
    s.velocity_m_s = &v;
    s.angular_velocity_rad_s = &w;
    s.radius_m = &r;
    return s;
  }
};

TEST(SnapshotKeeper, CopiesTheCrossSectionAndTheSpeed) {
  Particles p;
  p.x = {{0.01, 0.5, -0.02}, {-0.03, 0.1, 0.004}};
  p.v = {{3.0, 12.0, 4.0}, {0.0, 0.0, 0.0}};
  p.w = {{}, {}};
  p.r = {0.0015, 0.002};
  SnapshotKeeper keeper(0.08, 1.0);
  EXPECT_FALSE(keeper.last().has_value());
  EXPECT_FALSE(keeper.take_due().has_value());
  keeper.offer(p.at(0.0));
  const auto s = keeper.take_due();
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->drum_diameter_m, 0.08);
  EXPECT_EQ(s->x_m, (std::vector<float>{0.01f, -0.03f}));
  EXPECT_EQ(s->z_m, (std::vector<float>{-0.02f, 0.004f}));
  EXPECT_EQ(s->radius_m, (std::vector<float>{0.0015f, 0.002f}));
  EXPECT_EQ(s->speed_m_s, (std::vector<float>{13.0f, 0.0f}));  // |(3, 12, 4)|, y included
}

TEST(SnapshotKeeper, HandsOneOutPerIntervalAndKeepsTheNewest) {
  Particles p;
  p.x = {{0.0, 0.0, 0.0}};
  p.v = {{0.0, 0.0, 0.0}};
  p.w = {{}};
  p.r = {0.001};
  SnapshotKeeper keeper(0.08, 1.0);
  std::vector<double> taken;
  for (int k = 0; k <= 25; ++k) {
    keeper.offer(p.at(0.1 * k));
    if (k % 3 == 0)  // progress reports come at their own pace
      if (auto s = keeper.take_due()) taken.push_back(s->t_s);
  }
  ASSERT_EQ(taken.size(), 3u);
  EXPECT_DOUBLE_EQ(taken[0], 0.0);
  EXPECT_NEAR(taken[1], 1.2, 1e-12);
  EXPECT_NEAR(taken[2], 2.4, 1e-12);
  EXPECT_NEAR(keeper.last()->t_s, 2.5, 1e-12);
}

}  // namespace
}  // namespace repose::server
