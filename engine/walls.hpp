// Walls of the drum: a cylinder of radius R about the y axis (through the origin) and two flat
// end plates at y = +-L/2, or a periodic axial boundary of length L instead of the plates.
// Walls are kinematic: they rotate about +y at omega [rad/s] and feel no force. Plain values.
#pragma once

namespace repose::engine {

struct DrumWalls {
  double radius_m = 0.07;
  double length_m = 0.18;       // plate separation, or the period when periodic_axial
  bool periodic_axial = false;  // true: no end plates, y is periodic with period length_m
  bool cylinder = true;         // false: no cylinder (contact tests with a plate only)
  double omega_rad_s = 0.0;     // angular velocity about +y, cylinder and plates alike
};

}  // namespace repose::engine
