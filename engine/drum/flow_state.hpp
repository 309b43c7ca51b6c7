// FlowState: a drum's bed while it flows, as a finished rotation left it: the fill it came from,
// the particle density, the run that left it and its whole DemState. A warm start rotates it on
// under other friction or speed instead of starting from the bed at rest, skipping most of the
// spin-up. SI units (rpm as the spec has it). A plain value type.
#pragma once

#include <string>

#include "engine/dem_state.hpp"

namespace repose::engine {

struct FlowState {
  std::string fill_key;  // fill_key() of the spec that filled the drum
  double particle_density_kg_m3 = 0.0;
  double mu_s = 0.0;  // the run that left this state
  double mu_r = 0.0;
  double rpm = 0.0;
  double rotation_time_s = 0.0;  // how long that run (and those it started from) rotated
  DemState dem;
};

}  // namespace repose::engine
