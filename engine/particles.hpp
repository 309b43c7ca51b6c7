// Particles: the state of every sphere in structure-of-arrays form (one contiguous array per
// quantity), SI units. Owned by one DemSystem; not thread-safe on its own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/vec3.hpp"

namespace repose::engine {

// Reorders a per-particle array: element k becomes the old element old_of_new[k].
template <class T>
void reorder(std::vector<T>& a, const std::vector<std::uint32_t>& old_of_new) {
  std::vector<T> out(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) out[k] = a[old_of_new[k]];
  a.swap(out);
}

struct Particles {
  std::vector<Vec3> x;            // position [m]
  std::vector<Vec3> v;            // velocity [m/s]
  std::vector<Vec3> w;            // angular velocity [rad/s]
  std::vector<Vec3> f;            // force of the last evaluation [N]
  std::vector<Vec3> t;            // torque of the last evaluation [N m]
  std::vector<double> r;          // radius [m]
  std::vector<double> m;          // mass [kg]
  std::vector<double> inv_m;      // 1/mass [1/kg]
  std::vector<double> inv_i;      // 1/moment of inertia, (2/5) m r^2 for a sphere [1/(kg m^2)]
  std::vector<std::uint32_t> id;  // order of add(): a particle keeps it when the arrays are sorted

  std::size_t size() const { return x.size(); }
  void add(Vec3 position, double radius, double density, Vec3 velocity, Vec3 spin);
  // Reorders every array: the particle at new index k is the one at old index old_of_new[k].
  void permute(const std::vector<std::uint32_t>& old_of_new);
};

}  // namespace repose::engine
