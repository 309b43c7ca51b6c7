// Measurements of a settled bed at rest: free-surface height, bulk density (bed mass over the
// bulk volume under the surface) and the realised bulk fill fraction. Pure functions, SI units.
#pragma once

#include <vector>

#include "engine/vec3.hpp"

namespace repose::engine {

struct BedMetrics {
  double surface_z_m = 0.0;         // free-surface height relative to the axis
  double bulk_density_kg_m3 = 0.0;  // total mass / (segment area under the surface x length)
  double fill_fraction = 0.0;       // bulk volume / drum volume
};

// Area [m^2] of the part of a circle of radius r below the horizontal line z = h.
double circle_area_below(double r, double h);

// The surface is where the solid fraction of the central column (|x| < R/3), sampled in thin
// horizontal slabs, falls to half its value in the lower part of the bed.
BedMetrics measure_bed(const std::vector<Vec3>& x, const std::vector<double>& r,
                       double particle_density, double drum_radius, double length);

}  // namespace repose::engine
