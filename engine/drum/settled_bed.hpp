// A settled bed at rest: what filling and settling a drum produce. It depends only on the fill
// inputs (fill_key) and can be reused for any friction and speed. Positions and radii in m. A
// plain value type.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/vec3.hpp"

namespace repose::engine {

struct SettledBed {
  std::string fill_key;
  std::vector<Vec3> position_m;
  std::vector<double> radius_m;
  double particle_density_kg_m3 = 0.0;
  double settle_time_s = 0.0;
  std::int64_t settle_steps = 0;
  double final_energy_ratio = 0.0;  // translational E_kin / E_elastic when settling stopped
  bool settled = false;             // the ratio fell below settle_energy_ratio (else settle_max_s)
};

}  // namespace repose::engine
