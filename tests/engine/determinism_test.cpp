// Same seed and any thread count give bit-identical trajectories: every force sum runs in a
// fixed order whatever the OpenMP schedule.
#include <gtest/gtest.h>

#include <cstring>

#include "engine/drum_setup.hpp"
#include "engine/fill.hpp"

namespace repose::engine {
namespace {

std::vector<Vec3> trajectory_end(int threads) {
  DrumSpec spec;
  preset_spec("tiny", &spec);
  SizeDistribution psd;
  SizeDistribution::build(table1_psd(), spec.psd_scale, &psd);
  Random rng(spec.seed);
  const auto radii = sample_radii(psd, target_solid_volume(spec), rng);
  SettledBed bed;
  insert_particles(radii, 0.5 * spec.drum_diameter_m, spec.drum_length_m, true, rng,
                   &bed.position_m);
  bed.radius_m = radii;
  bed.particle_density_kg_m3 = particle_density(spec);
  DemSystem sys = rotating_system(spec, bed, psd, run_time_step(spec), threads);
  for (int s = 0; s < 4000; ++s) sys.step();  // falling, colliding, some contacts
  EXPECT_GT(sys.contact_count(), 0u);
  return sys.particles().x;
}

bool bit_equal(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST(Determinism, RepeatableAndIndependentOfThreadCount) {
  const auto one = trajectory_end(1);
  EXPECT_TRUE(bit_equal(one, trajectory_end(1)));
  EXPECT_TRUE(bit_equal(one, trajectory_end(2)));
  EXPECT_TRUE(bit_equal(one, trajectory_end(3)));
}

}  // namespace
}  // namespace repose::engine
