// Particle size distributions: a volume-cumulative table completed to 0 and 100 % by
// extrapolating the end bins' slopes (docs/contact-model.md §11 option A), converted to a number
// distribution per bin (weight = volume fraction / <r^3>_bin) and sampled with radius uniform
// in the bin, as MercuryDPM's PSD class does. Diameters in m. Plain values; thread-compatible.
#pragma once

#include <string>
#include <vector>

#include "engine/random.hpp"

namespace repose::engine {

// One point of a volume-cumulative particle size distribution.
struct PsdPoint {
  double diameter_m;         // unscaled diameter (the spec's psd_scale multiplies it)
  double cumulative_volume;  // fraction in [0, 1] of solid volume below diameter_m
};

class SizeDistribution {
 public:
  // `table` is unscaled and volume-cumulative; diameters are multiplied by `scale`. Returns an
  // empty error on success, else what is wrong with the table.
  static std::string build(const std::vector<PsdPoint>& table, double scale, SizeDistribution* out);

  double min_radius() const { return 0.5 * d_.front(); }
  double max_radius() const { return 0.5 * d_.back(); }
  // Mean particle volume under the number distribution [m^3].
  double mean_volume() const;
  // Draws one radius [m].
  double sample_radius(Random& rng) const;

  const std::vector<double>& diameters() const { return d_; }
  const std::vector<double>& cumulative() const { return p_; }

 private:
  std::vector<double> d_;       // bin edges [m], increasing, completed to 0 and 100 %
  std::vector<double> p_;       // volume-cumulative fraction at each edge
  std::vector<double> number_;  // cumulative number weight per bin (last = 1)
};

// Volume-weighted percentile (0..1) of a set of radii, as a diameter [m]: the diameter below
// which `fraction` of the solid volume lies (linear between sorted particles).
double volume_percentile_diameter(std::vector<double> radii, double fraction);

}  // namespace repose::engine
