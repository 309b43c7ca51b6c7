// DemSystem's observables of its current state (dem_system.hpp): kinetic and elastic energy,
// centre of mass, momentum, health and the contact count. Read-only sweeps over the particles,
// apart from the stepping in dem_system.cpp and the force passes in dem_forces.cpp.
#include <cmath>

#include "engine/contact/geometry.hpp"
#include "engine/dem_system.hpp"

namespace repose::engine {

Vec3 DemSystem::pair_offset(Vec3 xi, Vec3 xj) const {
  Vec3 d = xi - xj;
  if (walls_.periodic_axial) d.y = nearest_image(d.y, walls_.length_m, inv_length_);
  return d;
}

double DemSystem::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    e += 0.5 * p_.m[i] * norm2(p_.v[i]) + 0.5 / p_.inv_i[i] * norm2(p_.w[i]);
  }
  return e;
}

double DemSystem::translational_kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) e += 0.5 * p_.m[i] * norm2(p_.v[i]);
  return e;
}

double DemSystem::elastic_energy() const {
  double e = 0.0;
  const auto& hist = list_.history();
  const double half = 0.5 * walls_.length_m;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const Vec3 xi = p_.x[i];
    const double ri = p_.r[i];
    for (std::uint32_t k = list_.begin(i); k < list_.begin(i + 1); ++k) {
      const std::uint32_t j = list_.partner(k);
      const PairGeometry g = pair_geometry(pair_offset(xi, p_.x[j]), ri, p_.r[j]);
      if (g.delta > 0.0) e += contact_elastic_energy(table_.particle, g.r_eff, g.delta, hist[k]);
    }
    const WallHistory& h = wall_history_[i];
    auto wall = [&](const ContactParams& params, const WallGeometry& g, Wall kind) {
      if (g.delta > 0.0) e += contact_elastic_energy(params, ri, g.delta, h[kind]);
    };
    if (walls_.cylinder)
      wall(table_.cylinder, cylinder_geometry(xi, ri, walls_.radius_m), kCylinder);
    if (!walls_.periodic_axial) {
      wall(table_.end_wall, end_wall_geometry(xi, ri, half, 1.0), kTopPlate);
      wall(table_.end_wall, end_wall_geometry(xi, ri, half, -1.0), kBottomPlate);
    }
  }
  return e;
}

Vec3 DemSystem::centre_of_mass() const {
  Vec3 s{};
  double mass = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    s += p_.m[i] * p_.x[i];
    mass += p_.m[i];
  }
  return mass > 0.0 ? (1.0 / mass) * s : s;
}

Vec3 DemSystem::momentum() const {
  Vec3 s{};
  for (std::size_t i = 0; i < p_.size(); ++i) s += p_.m[i] * p_.v[i];
  return s;
}

bool DemSystem::healthy() const {
  const double lim_r = walls_.radius_m * 1.05;
  const double lim_y = 0.5 * walls_.length_m * 1.05 + 0.01;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const Vec3 x = p_.x[i], v = p_.v[i];
    if (!std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z)) return false;
    if (walls_.cylinder && x.x * x.x + x.z * x.z > lim_r * lim_r) return false;
    if (!walls_.periodic_axial && std::fabs(x.y) > lim_y) return false;
  }
  return true;
}

std::size_t DemSystem::contact_count() const {
  std::size_t c = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (std::uint32_t k = list_.begin(i); k < list_.begin(i + 1); ++k) {
      const std::uint32_t j = list_.partner(k);
      if (spheres_touch(pair_offset(p_.x[i], p_.x[j]), p_.r[i], p_.r[j])) ++c;
    }
  }
  return c;
}

}  // namespace repose::engine
