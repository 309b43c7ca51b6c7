#include "engine/particles.hpp"

#include <cmath>

namespace repose::engine {

void Particles::add(Vec3 position, double radius, double density, Vec3 velocity, Vec3 spin) {
  const double mass = (4.0 / 3.0) * M_PI * radius * radius * radius * density;
  x.push_back(position);
  v.push_back(velocity);
  w.push_back(spin);
  f.push_back({});
  t.push_back({});
  r.push_back(radius);
  m.push_back(mass);
  inv_m.push_back(1.0 / mass);
  inv_i.push_back(1.0 / (0.4 * mass * radius * radius));
}

}  // namespace repose::engine
