// FlowState: a drum's bed while it flows, as a finished rotation left it: the fill it came from,
// the particle density, the run that left it and its whole DemState. A warm start rotates it on
// under other friction or speed instead of starting from the bed at rest, skipping most of the
// spin-up. SI units (rpm as the spec has it). A plain value type.
#pragma once

#include <cmath>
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

// Where a flow sits in a sweep: the friction and drum speed it flows under.
struct FlowPoint {
  double mu_s = 0.0;
  double mu_r = 0.0;
  double rpm = 0.0;
};

// How far a warm start from flow a to point b jumps, the measure warm starts pick their
// neighbour by: Euclidean, with speed in units of 25 rpm (the paper's 5-30 rpm span) and the
// friction coefficients as they are (their span is 0.05-1).
inline double flow_distance(const FlowPoint& a, const FlowPoint& b) {
  constexpr double kRpmUnit = 25.0;
  const double ds = a.mu_s - b.mu_s, dr = a.mu_r - b.mu_r, dw = (a.rpm - b.rpm) / kRpmUnit;
  return std::sqrt(ds * ds + dr * dr + dw * dw);
}

}  // namespace repose::engine
