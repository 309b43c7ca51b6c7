#include "engine/psd.hpp"

#include <algorithm>
#include <cmath>

namespace repose::engine {

std::string SizeDistribution::build(const std::vector<PsdPoint>& table, double scale,
                                    SizeDistribution* out) {
  if (table.size() < 2) return "needs at least two points";
  if (!(scale > 0.0)) return "scale must be > 0";
  std::vector<double> d, p;
  for (const PsdPoint& q : table) {
    if (!(q.diameter_m > 0.0)) return "diameters must be > 0";
    if (!(q.cumulative_volume >= 0.0 && q.cumulative_volume <= 1.0))
      return "cumulative volume fractions must lie in [0, 1]";
    if (!d.empty() && (q.diameter_m * scale <= d.back() || q.cumulative_volume <= p.back()))
      return "diameters and cumulative fractions must both increase";
    d.push_back(q.diameter_m * scale);
    p.push_back(q.cumulative_volume);
  }
  // Complete the ends with the slope of the end bins (never below 10 % of the first diameter).
  if (p.front() > 0.0) {
    const double slope = (p[1] - p[0]) / (d[1] - d[0]);
    d.insert(d.begin(), std::max(0.1 * d[0], d[0] - p[0] / slope));
    p.insert(p.begin(), 0.0);
  }
  if (p.back() < 1.0) {
    const std::size_t n = d.size();
    const double slope = (p[n - 1] - p[n - 2]) / (d[n - 1] - d[n - 2]);
    d.push_back(d.back() + (1.0 - p.back()) / slope);
    p.push_back(1.0);
  }
  SizeDistribution s;
  s.d_ = d;
  s.p_ = p;
  double total = 0.0;
  for (std::size_t b = 0; b + 1 < d.size(); ++b) {
    const double a = 0.5 * d[b], c = 0.5 * d[b + 1];
    const double mean_r3 = (a + c) * (a * a + c * c) / 4.0;
    total += (p[b + 1] - p[b]) / mean_r3;
    s.number_.push_back(total);
  }
  for (double& w : s.number_) w /= total;
  s.number_.back() = 1.0;
  *out = s;
  return {};
}

double SizeDistribution::mean_volume() const {
  double v = 0.0, prev = 0.0;
  for (std::size_t b = 0; b < number_.size(); ++b) {
    const double a = 0.5 * d_[b], c = 0.5 * d_[b + 1];
    const double mean_r3 = (a + c) * (a * a + c * c) / 4.0;
    v += (number_[b] - prev) * (4.0 / 3.0) * M_PI * mean_r3;
    prev = number_[b];
  }
  return v;
}

double SizeDistribution::sample_radius(Random& rng) const {
  const double u = rng.uniform();
  const std::size_t b = static_cast<std::size_t>(
      std::upper_bound(number_.begin(), number_.end(), u) - number_.begin());
  const std::size_t bin = std::min(b, number_.size() - 1);
  return 0.5 * rng.uniform(d_[bin], d_[bin + 1]);
}

double volume_percentile_diameter(std::vector<double> radii, double fraction) {
  if (radii.empty()) return 0.0;
  std::sort(radii.begin(), radii.end());
  double total = 0.0;
  for (double r : radii) total += r * r * r;
  double acc = 0.0;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    const double next = acc + radii[i] * radii[i] * radii[i];
    if (next >= fraction * total) {
      if (i == 0) return 2.0 * radii[0];
      const double f = (fraction * total - acc) / (next - acc);
      return 2.0 * (radii[i - 1] + f * (radii[i] - radii[i - 1]));
    }
    acc = next;
  }
  return 2.0 * radii.back();
}

}  // namespace repose::engine
