// Synthetic measured datasets for the diagnosis tests: the truth is the Table 4 fit column
// 35.88 (1 + 0.616 Fr) at mu_s = 0.8, mu_r = 0.35 (optionally with a friction part), times an
// effect no column announces (one covariate, two at once, a hinge, a curvature in speed, a
// compound), plus Gaussian noise and optionally gross outliers, among unrelated covariate columns
// and a label column. Deterministic per seed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "model/measurements.hpp"
#include "model/observation.hpp"

namespace repose::model::testing {

enum class SyntheticEffect {
  kNone,
  kCovariate,
  kTwoCovariates,  // (1 + size rel(x1)) (1 + size rel(x2))
  kHinge,          // 1 + size max(0, x1 - knee) / (hi - knee): size reached at the top
  kSpeedSquare,
  kProduct,
  kRatio
};

struct SyntheticSpec {
  std::size_t n = 30;
  std::uint64_t seed = 1;
  SyntheticEffect effect = SyntheticEffect::kNone;
  double size = 0.04;             // relative size of the effect over the covariate's range
  double noise_sd_deg = 0.35;     // true scatter
  double stated_sd_factor = 1.0;  // aor_sd_deg column = factor x true scatter
  bool with_sd_column = true;
  std::size_t gross_outliers = 0;  // rows shifted by +-gross_deg (alternating sign)
  double gross_deg = 8.0;
};

// The unrelated covariates every set carries, with their ranges.
struct CovariateRange {
  const char* name;
  double lo, hi;
};
inline const std::vector<CovariateRange>& synthetic_covariates() {
  static const std::vector<CovariateRange> c = {
      {"humidity_pct", 20.0, 80.0},  {"temperature_c", 15.0, 35.0}, {"fill_fraction", 0.25, 0.50},
      {"drum_length_m", 0.10, 0.30}, {"d50_mm", 0.5, 1.5},          {"end_wall_mu_s", 0.05, 0.60},
  };
  return c;
}

struct SyntheticSet {
  MeasurementColumns columns;
  std::vector<std::string> truth_variables;  // empty for kNone
  double knee = 0.0;                         // kHinge: the true knee
  double knee_range = 0.0;                   // kHinge: the covariate's range, hi - lo
  std::vector<std::size_t> outlier_rows;     // 1-based, ascending
};

inline SyntheticSet make_synthetic(const SyntheticSpec& spec) {
  std::mt19937_64 rng(spec.seed * 7919 + 17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, spec.noise_sd_deg);
  const auto& cov = synthetic_covariates();
  // Which covariates carry the effect depends on the seed, so tests cover several columns.
  const std::size_t i1 = spec.seed % cov.size();
  const std::size_t i2 = (i1 + 1 + spec.seed / cov.size() % (cov.size() - 1)) % cov.size();

  SyntheticSet out;
  // The knee sits at 35, 45, 55 or 65 % of the covariate's range, by seed.
  const double knee =
      cov[i1].lo + (0.35 + 0.1 * static_cast<double>(spec.seed % 4)) * (cov[i1].hi - cov[i1].lo);
  // Gross outliers: distinct rows drawn with their own generator, so the rest of the set is the
  // same with and without them.
  std::mt19937_64 orng(spec.seed * 104729 + 3);
  std::vector<bool> gross(spec.n, false);
  for (std::size_t k = 0; k < std::min(spec.gross_outliers, spec.n);) {
    const std::size_t row = orng() % spec.n;
    if (gross[row]) continue;
    gross[row] = true;
    ++k;
  }
  MeasurementColumns& c = out.columns;
  c.numeric_names = {"rpm", "mu_s", "mu_r", "aor_deg"};
  if (spec.with_sd_column) c.numeric_names.push_back("aor_sd_deg");
  for (const auto& cr : cov) c.numeric_names.push_back(cr.name);
  c.numeric.assign(c.numeric_names.size(), {});
  c.label_names = {"batch"};
  c.labels.assign(1, {});
  for (std::size_t i = 0; i < spec.n; ++i) {
    const double rpm = 2.0 + 43.0 * u(rng);
    const double fr = froude_from_rpm(rpm, kPaperDrumDiameterM);
    std::vector<double> x;
    for (const auto& cr : cov) x.push_back(cr.lo + (cr.hi - cr.lo) * u(rng));
    auto rel = [&](std::size_t k) {  // -1..1 over the covariate's range
      return (x[k] - 0.5 * (cov[k].lo + cov[k].hi)) / (0.5 * (cov[k].hi - cov[k].lo));
    };
    double factor = 1.0;
    switch (spec.effect) {
      case SyntheticEffect::kNone:
        break;
      case SyntheticEffect::kCovariate:
        factor = 1.0 + spec.size * rel(i1);
        break;
      case SyntheticEffect::kTwoCovariates:
        factor = (1.0 + spec.size * rel(i1)) * (1.0 + spec.size * rel(i2));
        break;
      case SyntheticEffect::kHinge:
        factor = 1.0 + spec.size * std::max(0.0, x[i1] - knee) / (cov[i1].hi - knee);
        break;
      case SyntheticEffect::kSpeedSquare:
        factor = 1.0 + spec.size * fr * fr / (0.4 * 0.4);  // size at Fr = 0.4
        break;
      case SyntheticEffect::kProduct: {
        const double m1 = 0.5 * (cov[i1].lo + cov[i1].hi), m2 = 0.5 * (cov[i2].lo + cov[i2].hi);
        factor = 1.0 + spec.size * (x[i1] * x[i2] / (m1 * m2) - 1.0);
        break;
      }
      case SyntheticEffect::kRatio: {
        const double m1 = 0.5 * (cov[i1].lo + cov[i1].hi), m2 = 0.5 * (cov[i2].lo + cov[i2].hi);
        factor = 1.0 + spec.size * ((x[i1] / x[i2]) / (m1 / m2) - 1.0);
        break;
      }
    }
    double aor = 35.88 * (1.0 + 0.616 * fr) * factor + noise(rng);
    if (gross[i]) {
      aor += out.outlier_rows.size() % 2 ? -spec.gross_deg : spec.gross_deg;
      out.outlier_rows.push_back(i + 1);
    }
    std::size_t k = 0;
    c.numeric[k++].push_back(rpm);
    c.numeric[k++].push_back(0.8);
    c.numeric[k++].push_back(0.35);
    c.numeric[k++].push_back(aor);
    if (spec.with_sd_column) c.numeric[k++].push_back(spec.noise_sd_deg * spec.stated_sd_factor);
    for (double v : x) c.numeric[k++].push_back(v);
    c.labels[0].push_back(i % 2 ? "lot-a" : "lot-b");
  }
  switch (spec.effect) {
    case SyntheticEffect::kNone:
      break;
    case SyntheticEffect::kCovariate:
      out.truth_variables = {cov[i1].name};
      break;
    case SyntheticEffect::kHinge:
      out.truth_variables = {cov[i1].name};
      out.knee = knee;
      out.knee_range = cov[i1].hi - cov[i1].lo;
      break;
    case SyntheticEffect::kSpeedSquare:
      out.truth_variables = {"froude"};
      break;
    case SyntheticEffect::kTwoCovariates:
    case SyntheticEffect::kProduct:
    case SyntheticEffect::kRatio:
      out.truth_variables = {cov[i1].name, cov[i2].name};
      break;
  }
  return out;
}

}  // namespace repose::model::testing
