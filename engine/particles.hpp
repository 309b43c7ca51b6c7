// Particles: the state of every sphere in structure-of-arrays form (one contiguous array per
// quantity), SI units. Owned by one DemSystem; not thread-safe on its own.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/vec3.hpp"

namespace repose::engine {

struct Particles {
  std::vector<Vec3> x;        // position [m]
  std::vector<Vec3> v;        // velocity [m/s]
  std::vector<Vec3> w;        // angular velocity [rad/s]
  std::vector<Vec3> f;        // force of the last evaluation [N]
  std::vector<Vec3> t;        // torque of the last evaluation [N m]
  std::vector<double> r;      // radius [m]
  std::vector<double> m;      // mass [kg]
  std::vector<double> inv_m;  // 1/mass [1/kg]
  std::vector<double> inv_i;  // 1/moment of inertia, (2/5) m r^2 for a sphere [1/(kg m^2)]

  std::size_t size() const { return x.size(); }
  void add(Vec3 position, double radius, double density, Vec3 velocity, Vec3 spin);
};

}  // namespace repose::engine
