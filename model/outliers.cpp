#include "model/outliers.hpp"

#include <algorithm>
#include <cmath>

namespace repose::model {
namespace {

constexpr double kMadToSd = 1.4826;  // 1 / Phi^-1(3/4)

double median(std::vector<double> v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  const double hi = v[mid];
  if (v.size() % 2 == 1) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + mid));
}

}  // namespace

double robust_sd(std::span<const double> r) {
  if (r.size() < 2) return 0.0;
  const double m = median({r.begin(), r.end()});
  std::vector<double> dev;
  dev.reserve(r.size());
  for (double v : r) dev.push_back(std::abs(v - m));
  return kMadToSd * median(std::move(dev));
}

std::vector<Outlier> find_outliers(std::span<const double> r, double z_limit) {
  std::vector<Outlier> out;
  const double sd = robust_sd(r);
  if (!(sd > 0.0)) return out;
  const double m = median({r.begin(), r.end()});
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double z = (r[i] - m) / sd;
    if (std::abs(z) > z_limit) out.push_back({i + 1, r[i], z});
  }
  return out;
}

}  // namespace repose::model
