// Synthetic AoR series for the statistics tests: AR(1) noise about a mean, the stand-in for a
// steady drum's autocorrelated angle. x_i = phi x_(i-1) + e_i with unit normal e_i, so the
// integrated autocorrelation time is (1 + phi) / (1 - phi) samples. Test-only.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/random.hpp"

namespace repose::engine {

// Normal deviates by Box-Muller from the engine's generator.
inline double normal(Random& rng) {
  const double u1 = std::max(rng.uniform(), 1e-300), u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

// n samples of AR(1) about `mean`, started in the stationary distribution.
inline std::vector<double> ar1(Random& rng, double phi, int n, double mean = 40.0) {
  std::vector<double> y(n);
  double x = normal(rng) / std::sqrt(1.0 - phi * phi);
  for (int i = 0; i < n; ++i) {
    y[i] = mean + x;
    x = phi * x + normal(rng);
  }
  return y;
}

}  // namespace repose::engine
