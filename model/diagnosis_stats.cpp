#include "model/diagnosis_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace repose::model {
namespace {

constexpr double kEps = 1e-15;
constexpr double kTiny = 1e-300;
constexpr int kMaxIterations = 100000;

// ln Gamma(z) for z > 0 by the Lanczos approximation (g = 7, nine terms; ~1e-15 relative).
// Written here rather than calling std::lgamma, which writes the global signgam and is not
// thread-safe.
double log_gamma(double z) {
  static constexpr double kCoeff[9] = {
      0.99999999999980993,  676.5203681218851,     -1259.1392167224028,
      771.32342877765313,   -176.61502916214059,   12.507343278686905,
      -0.13857109526572012, 9.9843695780195716e-6, 1.5056327351493116e-7};
  constexpr double kPi = 3.14159265358979323846;
  if (z < 0.5) return std::log(kPi / std::sin(kPi * z)) - log_gamma(1.0 - z);
  z -= 1.0;
  double sum = kCoeff[0];
  for (int i = 1; i < 9; ++i) sum += kCoeff[i] / (z + i);
  const double t = z + 7.5;
  return 0.5 * std::log(2.0 * kPi) + (z + 0.5) * std::log(t) - t + std::log(sum);
}

// Lower series: P(a, x) for x < a + 1.
double gamma_p_series(double a, double x) {
  double term = 1.0 / a;
  double sum = term;
  for (int k = 1; k < kMaxIterations; ++k) {
    term *= x / (a + k);
    sum += term;
    if (std::abs(term) < std::abs(sum) * kEps) break;
  }
  return sum * std::exp(-x + a * std::log(x) - log_gamma(a));
}

// Upper continued fraction (modified Lentz): Q(a, x) for x >= a + 1.
double gamma_q_fraction(double a, double x) {
  double b = x + 1.0 - a;
  double c = 1.0 / kTiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < kMaxIterations; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kEps) break;
  }
  return std::exp(-x + a * std::log(x) - log_gamma(a)) * h;
}

// Continued fraction of the incomplete beta (modified Lentz), valid for x < (a+1)/(a+b+2).
double beta_fraction(double a, double b, double x) {
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m < kMaxIterations; ++m) {
    const double m2 = 2.0 * m;
    double num = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + num * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + num / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + num * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + num / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kEps) break;
  }
  return h;
}

}  // namespace

double regularized_gamma_q(double a, double x) {
  if (!(a > 0.0) || !(x >= 0.0)) throw std::invalid_argument("regularized_gamma_q: a > 0, x >= 0");
  if (x == 0.0) return 1.0;
  if (std::isinf(x)) return 0.0;
  if (x < a + 1.0) return std::clamp(1.0 - gamma_p_series(a, x), 0.0, 1.0);
  return std::clamp(gamma_q_fraction(a, x), 0.0, 1.0);
}

double regularized_beta(double a, double b, double x) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0 && x <= 1.0)) {
    throw std::invalid_argument("regularized_beta: a > 0, b > 0, 0 <= x <= 1");
  }
  if (x == 0.0) return 0.0;
  if (x == 1.0) return 1.0;
  const double log_front =
      log_gamma(a + b) - log_gamma(a) - log_gamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1.0) / (a + b + 2.0)) {
    return std::clamp(std::exp(log_front) * beta_fraction(a, b, x) / a, 0.0, 1.0);
  }
  return std::clamp(1.0 - std::exp(log_front) * beta_fraction(b, a, 1.0 - x) / b, 0.0, 1.0);
}

double chi2_sf(double x, double dof) {
  if (!(x > 0.0)) return 1.0;
  return regularized_gamma_q(0.5 * dof, 0.5 * x);
}

double f_sf(double f, double d1, double d2) {
  if (!(f > 0.0)) return 1.0;
  if (std::isinf(f)) return 0.0;
  return regularized_beta(0.5 * d2, 0.5 * d1, d2 / (d2 + d1 * f));
}

double gaussian_bic(double chi2, int p, int n) {
  const double floor = std::numeric_limits<double>::min();
  return n * std::log(std::max(chi2, floor) / n) + p * std::log(static_cast<double>(n));
}

NestedComparison compare_nested(double chi2_small, int p_small, double chi2_large, int p_large,
                                int n) {
  if (p_large <= p_small)
    throw std::invalid_argument("compare_nested: p_large must exceed p_small");
  NestedComparison out;
  const int extra = p_large - p_small;
  const int dof = n - p_large;
  const double drop = std::max(0.0, chi2_small - chi2_large);
  out.lr_p_value = chi2_sf(drop, extra);
  out.delta_bic = gaussian_bic(chi2_large, p_large, n) - gaussian_bic(chi2_small, p_small, n);
  if (dof <= 0) {
    // A saturated larger model leaves no residual to judge the drop against.
    out.f_statistic = 0.0;
    out.f_p_value = 1.0;
    return out;
  }
  if (chi2_large <= 0.0) {
    out.f_statistic = std::numeric_limits<double>::infinity();
    out.f_p_value = drop > 0.0 ? 0.0 : 1.0;
    return out;
  }
  out.f_statistic = (drop / extra) / (chi2_large / dof);
  out.f_p_value = f_sf(out.f_statistic, extra, dof);
  return out;
}

}  // namespace repose::model
