// DemState: the complete dynamic state of a DemSystem: every particle's position, velocity, spin,
// radius and identity, and the springs of every contact (pair and wall), so that a run can carry
// on from it in another system, with other contact parameters or another wall speed (a warm
// start). SI units. A plain value type.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/contact/params.hpp"
#include "engine/vec3.hpp"

namespace repose::engine {

// The springs of one particle pair, i < j by index in the state's particle order; the tangential
// spring is stored as the neighbour list keeps it for the pair (i first).
struct PairSpring {
  std::uint32_t i = 0;
  std::uint32_t j = 0;
  ContactHistory spring;
};

// A particle's springs with the cylinder, the top plate and the bottom plate.
using WallSprings = std::array<ContactHistory, 3>;

struct DemState {
  std::vector<Vec3> position_m;
  std::vector<Vec3> velocity_m_s;
  std::vector<Vec3> angular_velocity_rad_s;
  // Force [N] and torque [N m] of the last evaluation: a restored system steps on with them,
  // since evaluating the state again would advance every spring a second time.
  std::vector<Vec3> force_n;
  std::vector<Vec3> torque_n_m;
  std::vector<double> radius_m;
  std::vector<std::uint32_t> id;          // Particles::id
  std::vector<PairSpring> pair_springs;   // pairs with a non-zero spring, sorted by (i, j)
  std::vector<WallSprings> wall_springs;  // per particle
  std::vector<std::uint8_t> wall_touch;   // per particle: bit 1 << wall when touching it
};

// Empty when the state is consistent (every per-particle array as long as position_m, positive
// finite radii, pairs sorted by (i, j) with i < j < n), else the first fault.
std::string state_error(const DemState& state);

}  // namespace repose::engine
