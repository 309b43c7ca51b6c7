// Size distribution against docs/contact-model.md §11 (option A numbers) and the Table 1
// percentiles.
#include "engine/psd.hpp"

#include <gtest/gtest.h>

#include "engine/drum/fill.hpp"
#include "engine/drum/spec.hpp"
#include "engine/drum/time_step.hpp"

namespace repose::engine {
namespace {

TEST(Psd, OptionAEndsAndNumberFractions) {
  SizeDistribution psd;
  ASSERT_EQ(SizeDistribution::build(table1_psd(), 5.0, &psd), "");
  EXPECT_NEAR(2 * psd.min_radius(), 1.841e-3, 2e-6);
  EXPECT_NEAR(2 * psd.max_radius(), 7.465e-3, 2e-6);
  // Number fractions per bin (MercuryDPM conversion): 0.444, 0.245, 0.177, 0.090, 0.030, 0.013.
  Random rng(7);
  const double edges[] = {1.841e-3, 2.530e-3, 3.5635e-3, 4.523e-3, 5.615e-3, 6.725e-3, 7.465e-3};
  const double expected[] = {0.444, 0.245, 0.177, 0.090, 0.030, 0.013};
  int counts[6] = {0, 0, 0, 0, 0, 0};
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double d = 2 * psd.sample_radius(rng);
    for (int b = 0; b < 6; ++b)
      if (d >= edges[b] && d < edges[b + 1]) ++counts[b];
  }
  for (int b = 0; b < 6; ++b) EXPECT_NEAR(counts[b] / double(n), expected[b], 0.004) << "bin " << b;
}

TEST(Psd, SampledVolumePercentilesReproduceTable1) {
  SizeDistribution psd;
  ASSERT_EQ(SizeDistribution::build(table1_psd(), 5.0, &psd), "");
  Random rng(11);
  std::vector<double> radii;
  for (int i = 0; i < 100000; ++i) radii.push_back(psd.sample_radius(rng));
  EXPECT_NEAR(volume_percentile_diameter(radii, 0.10) / 2.530e-3, 1.0, 0.02);
  EXPECT_NEAR(volume_percentile_diameter(radii, 0.50) / 4.523e-3, 1.0, 0.02);
  EXPECT_NEAR(volume_percentile_diameter(radii, 0.90) / 6.725e-3, 1.0, 0.02);
}

TEST(Psd, RejectsMalformedTables) {
  SizeDistribution psd;
  EXPECT_NE(SizeDistribution::build({{1e-3, 0.2}}, 1.0, &psd), "");
  EXPECT_NE(SizeDistribution::build({{1e-3, 0.5}, {0.9e-3, 0.7}}, 1.0, &psd), "");
  EXPECT_NE(SizeDistribution::build({{1e-3, 0.5}, {2e-3, 0.4}}, 1.0, &psd), "");
  EXPECT_NE(SizeDistribution::build({{1e-3, 0.5}, {2e-3, 1.4}}, 1.0, &psd), "");
}

TEST(PaperPreset, ParticleCountTimeStepAndMass) {
  DrumSpec spec;
  ASSERT_TRUE(preset_spec("paper", &spec));
  // §9: M = 0.40 x 2.7709e-3 m^3 x 368 kg/m^3 = 0.408 kg; §11: N about 25.8k, dt = 0.1 s / 4089.
  EXPECT_NEAR(target_solid_volume(spec) * particle_density(spec), 0.408, 0.001);
  EXPECT_NEAR(estimated_particles(spec) / 25800.0, 1.0, 0.02);
  EXPECT_NEAR(run_time_step(spec), 0.1 / 4089, 1e-12);
  EXPECT_NEAR(particle_density(spec), 634.5, 0.1);
}

TEST(Fill, InsertionIsNonOverlappingAndInsideTheDrum) {
  DrumSpec spec;
  ASSERT_TRUE(preset_spec("tiny", &spec));
  const std::optional<SizeDistribution> psd = spec_psd(spec);
  ASSERT_TRUE(psd);
  Random rng(3);
  const auto radii = sample_radii(*psd, target_solid_volume(spec), rng);
  std::vector<Vec3> x;
  ASSERT_EQ(insert_particles(radii, 0.5 * spec.drum_diameter_m, spec.drum_length_m, true, rng, &x),
            "");
  const double big_r = 0.5 * spec.drum_diameter_m, len = spec.drum_length_m;
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_LE(std::hypot(x[i].x, x[i].z) + radii[i], big_r + 1e-12);
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      Vec3 d = x[i] - x[j];
      d.y -= len * std::nearbyint(d.y / len);
      EXPECT_GE(norm(d), radii[i] + radii[j] - 1e-12);
    }
  }
}

}  // namespace
}  // namespace repose::engine
