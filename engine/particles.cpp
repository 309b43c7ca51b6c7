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
  id.push_back(static_cast<std::uint32_t>(id.size()));
}

void Particles::permute(const std::vector<std::uint32_t>& old_of_new) {
  reorder(x, old_of_new);
  reorder(v, old_of_new);
  reorder(w, old_of_new);
  reorder(f, old_of_new);
  reorder(t, old_of_new);
  reorder(r, old_of_new);
  reorder(m, old_of_new);
  reorder(inv_m, old_of_new);
  reorder(inv_i, old_of_new);
  reorder(id, old_of_new);
}

}  // namespace repose::engine
