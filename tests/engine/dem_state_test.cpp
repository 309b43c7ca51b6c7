// DemSystem::state() and restore(): a system rebuilt from a state carries on along the same
// trajectory as the one that left it, up to the rounding of a fresh neighbour list's summation
// order, because every pair and wall spring comes back loaded. The same state with its springs
// dropped does not: the control that shows the comparison can fail.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/drum/fill.hpp"
#include "tests/engine/inserted_tiny_drum.hpp"

namespace repose::engine {
namespace {

// Largest position difference [m] between two systems' particles, matched by Particles::id.
double max_difference(const DemSystem& a, const DemSystem& b) {
  const Particles& pa = a.particles();
  const Particles& pb = b.particles();
  std::vector<std::size_t> index_a(pa.size());
  for (std::size_t k = 0; k < pa.size(); ++k) index_a[pa.id[k]] = k;
  double d = 0.0;
  for (std::size_t k = 0; k < pb.size(); ++k)
    d = std::max(d, norm(pa.x[index_a[pb.id[k]]] - pb.x[k]));
  return d;
}

class DemStateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int s = 0; s < 1500; ++s) original_.step();  // falling and piling: loaded springs
    state_ = original_.state();
    ASSERT_TRUE(state_error(state_).empty()) << state_error(state_);
  }
  DemSystem original_ = testing::inserted_tiny_drum(1);
  DemState state_;
};

TEST_F(DemStateTest, StateHoldsEveryParticleAndTheLoadedSprings) {
  EXPECT_EQ(state_.position_m.size(), original_.particles().size());
  EXPECT_GT(state_.pair_springs.size(), original_.contact_count() / 2);
  std::size_t wall = 0;
  for (const WallSprings& w : state_.wall_springs) wall += norm2(w[0].xi) > 0.0 ? 1 : 0;
  EXPECT_GT(wall, 10u) << "particles with a loaded cylinder spring";
}

TEST_F(DemStateTest, RestoredSystemFollowsTheSameTrajectory) {
  DrumSpec spec;
  preset_spec("tiny", &spec);
  const SizeDistribution psd = *spec_psd(spec);
  const FlowState flow{"", particle_density(spec), 0, 0, 0, 0, state_};
  DemSystem copy = rotating_system(spec, flow, psd, original_.dt(), 1);
  EXPECT_EQ(copy.contact_count(), original_.contact_count());
  for (int s = 0; s < 500; ++s) {
    original_.step();
    copy.step();
  }
  EXPECT_LT(max_difference(original_, copy), 1e-9) << "m after 500 steps";

  // The control: the same positions and velocities without their springs drift apart.
  DemState bare = state_;
  bare.pair_springs.clear();
  for (WallSprings& w : bare.wall_springs) w = {};
  DemSystem springless = rotating_system(
      spec, FlowState{"", flow.particle_density_kg_m3, 0, 0, 0, 0, bare}, psd, copy.dt(), 1);
  DemSystem reference = rotating_system(spec, flow, psd, copy.dt(), 1);
  for (int s = 0; s < 500; ++s) {
    springless.step();
    reference.step();
  }
  EXPECT_GT(max_difference(reference, springless), 1e-7) << "m: dropping the springs shows";
}

TEST(DemStateError, NamesTheFault) {
  DemState s;
  s.position_m = {{0, 0, 0}, {1e-3, 0, 0}};
  s.velocity_m_s = s.angular_velocity_rad_s = s.force_n = s.torque_n_m = s.position_m;
  s.radius_m = {1e-3, 1e-3};
  s.id = {0, 1};
  s.wall_springs.resize(2);
  s.wall_touch.resize(2);
  EXPECT_EQ(state_error(s), "");
  s.pair_springs = {{1, 0, {}}};
  EXPECT_NE(state_error(s).find("out of order"), std::string::npos);
  s.pair_springs = {{0, 1, {}}, {0, 1, {}}};
  EXPECT_NE(state_error(s).find("sorted"), std::string::npos);
  s.pair_springs.clear();
  s.radius_m[1] = -1.0;
  EXPECT_NE(state_error(s).find("radius"), std::string::npos);
  s.radius_m.pop_back();
  EXPECT_NE(state_error(s).find("lengths"), std::string::npos);
}

}  // namespace
}  // namespace repose::engine
