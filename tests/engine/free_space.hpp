// Helpers for contact tests: a DemSystem with no cylinder, no gravity and either no walls
// (a long periodic box) or one flat plate, so single contacts can be studied in isolation.
#pragma once

#include "engine/contact/laws.hpp"
#include "engine/dem_system.hpp"

namespace repose::engine::testing {

// Softened polypropylene as in the paper drum (docs/contact-model.md §10, literal E*, G*).
inline ContactParams pp_params(double restitution, double mu_s, double mu_r) {
  ContactParams p;
  p.e_star = 1.325e6;
  p.g_star = 4.0e5;
  p.gamma_n = damping_ratio_from_restitution(restitution);
  p.mu_s = mu_s;
  p.mu_r = mu_r;
  return p;
}

inline constexpr double kDensity = 634.5;

// Walls with no cylinder and y periodic over `length` (no plates): free space for |y| << length.
inline DrumWalls free_space(double length = 10.0) {
  DrumWalls w;
  w.cylinder = false;
  w.periodic_axial = true;
  w.length_m = length;
  w.radius_m = 1.0;
  return w;
}

// Walls with only the two end plates, at y = +-length/2.
inline DrumWalls plates_only(double length) {
  DrumWalls w;
  w.cylinder = false;
  w.periodic_axial = false;
  w.length_m = length;
  w.radius_m = 1.0;
  return w;
}

}  // namespace repose::engine::testing
