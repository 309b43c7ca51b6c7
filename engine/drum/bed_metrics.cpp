#include "engine/drum/bed_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace repose::engine {

double circle_area_below(double r, double h) {
  const double c = std::clamp(h / r, -1.0, 1.0);
  return r * r * std::acos(-c) + h * std::sqrt(std::max(0.0, r * r - h * h));
}

BedMetrics measure_bed(const std::vector<Vec3>& x, const std::vector<double>& r,
                       double particle_density, double drum_radius, double length) {
  BedMetrics out;
  if (x.empty()) return out;
  double mass = 0.0, r_mean = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mass += (4.0 / 3.0) * M_PI * r[i] * r[i] * r[i] * particle_density;
    r_mean += r[i];
  }
  r_mean /= static_cast<double>(x.size());
  // Solid area fraction per slab of the column |x| < R/3: each sphere contributes the volume of
  // its slice between the slab's planes (exact for spheres wholly inside the column in x; spheres
  // straddling the column edge are counted by the share of their centre, which averages out).
  const double half_width = drum_radius / 3.0;
  const double slab = 0.5 * r_mean;
  const int nslab = static_cast<int>(std::ceil(2.0 * drum_radius / slab));
  std::vector<double> solid(nslab, 0.0);
  auto cap = [](double rad, double h) {  // volume of a sphere below height h from its bottom
    h = std::clamp(h, 0.0, 2.0 * rad);
    return M_PI * h * h * (3.0 * rad - h) / 3.0;
  };
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::fabs(x[i].x) > half_width) continue;
    const double bottom = x[i].z - r[i];
    const int lo = std::max(0, static_cast<int>((bottom + drum_radius) / slab));
    const int hi = std::min(nslab - 1, static_cast<int>((x[i].z + r[i] + drum_radius) / slab));
    for (int s = lo; s <= hi; ++s) {
      const double z0 = -drum_radius + s * slab;
      solid[s] += cap(r[i], z0 + slab - bottom) - cap(r[i], z0 - bottom);
    }
  }
  std::vector<double> fraction(nslab, 0.0);
  for (int s = 0; s < nslab; ++s) fraction[s] = solid[s] / (2.0 * half_width * length * slab);
  // Reference fraction: the median of slabs holding any solid, which lie mostly inside the bed.
  std::vector<double> filled;
  for (double f : fraction)
    if (f > 0.0) filled.push_back(f);
  if (filled.empty()) return out;
  std::nth_element(filled.begin(), filled.begin() + filled.size() / 2, filled.end());
  const double reference = filled[filled.size() / 2];
  int top = 0;
  for (int s = 0; s < nslab; ++s)
    if (fraction[s] >= 0.5 * reference) top = s;
  // Interpolate the half-fraction crossing inside the top slab pair.
  double surface = -drum_radius + (top + 1) * slab;
  if (top + 1 < nslab) {
    const double f0 = fraction[top], f1 = fraction[top + 1];
    if (f0 > f1) surface = -drum_radius + (top + 0.5 + (f0 - 0.5 * reference) / (f0 - f1)) * slab;
  }
  out.surface_z_m = surface;
  const double bulk_volume = circle_area_below(drum_radius, surface) * length;
  out.bulk_density_kg_m3 = mass / bulk_volume;
  out.fill_fraction = bulk_volume / (M_PI * drum_radius * drum_radius * length);
  return out;
}

}  // namespace repose::engine
