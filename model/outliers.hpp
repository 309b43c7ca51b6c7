// Outlying rows of a fit: residuals beyond a number of robust standard deviations, the scale
// taken from the median absolute deviation (1.4826 MAD, the Gaussian sd when there are no
// outliers), so that the outliers themselves do not inflate it. Pure functions; thread-safe.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace repose::model {

// A row whose residual lies beyond the limit.
struct Outlier {
  std::size_t row = 0;        // 1-based row of the dataset as given
  double residual_deg = 0.0;  // measured - model
  double z = 0.0;             // (residual - median residual) / robust sd
};

// 1.4826 x median(|r - median r|); 0 for fewer than two residuals.
double robust_sd(std::span<const double> residuals);

// Rows with |z| > z_limit, in row order. None when the robust sd is zero (an exact fit).
std::vector<Outlier> find_outliers(std::span<const double> residuals_deg, double z_limit);

}  // namespace repose::model
