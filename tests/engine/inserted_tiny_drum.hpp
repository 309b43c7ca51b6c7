// The tiny preset's particles inserted at random (not settled) and handed to a rotating drum:
// a bed that falls, collides and piles up, for tests of the integrator's bookkeeping.
#pragma once

#include "engine/drum_setup.hpp"
#include "engine/fill.hpp"

namespace repose::engine::testing {

inline DemSystem inserted_tiny_drum(int threads) {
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
  return rotating_system(spec, bed, psd, run_time_step(spec), threads);
}

}  // namespace repose::engine::testing
