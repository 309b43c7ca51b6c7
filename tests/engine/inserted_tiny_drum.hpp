// The tiny preset's particles inserted at random (not settled) and handed to a rotating drum:
// a bed that falls, collides and piles up, for tests of the integrator's bookkeeping.
#pragma once

#include "engine/drum/fill.hpp"
#include "engine/drum/setup.hpp"
#include "engine/drum/time_step.hpp"

namespace repose::engine::testing {

inline DemSystem inserted_tiny_drum(int threads) {
  DrumSpec spec;
  preset_spec("tiny", &spec);
  const SizeDistribution psd = *spec_psd(spec);
  SettledBed bed;
  fill_drum(spec, psd, &bed.radius_m, &bed.position_m);
  bed.particle_density_kg_m3 = particle_density(spec);
  return rotating_system(spec, bed, psd, run_time_step(spec, psd), threads);
}

}  // namespace repose::engine::testing
