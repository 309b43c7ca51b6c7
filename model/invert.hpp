// Inverse problems on a fitted Model: calibrate() here, rpm_for_target() in target_speed.hpp
// (included, as both are the model's inverses).
//  calibrate(): from AoR measured at one or more speeds, the locus of (mu_s, mu_r) consistent
//    with the data within its error (chi2 <= chi2_min + 3.84, one identified combination), the
//    point at a stated prior mu_s (or the locus point nearest it) with mu_r and its 95 % interval,
//    and a statement of what the drum can identify: for a speed-separable form only the friction
//    factor P(mu_s, mu_r), never mu_s and mu_r separately.
// Pure functions; thread-safe.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "model/fitted_model.hpp"
#include "model/observation.hpp"
#include "model/target_speed.hpp"

namespace repose::model {

inline constexpr double kDeltaChi2One95 = 3.841458820694124;  // 95 % quantile, chi2 with 1 dof

struct CalibrateOptions {
  double prior_mu_s = 0.8;
  Range mu_s_range{0.05, 1.0};  // the box searched (default: the paper's friction range)
  Range mu_r_range{0.05, 1.0};
  int mu_s_steps = 96;   // locus resolution in mu_s
  int mu_r_steps = 192;  // scan resolution in mu_r before refining the interval ends
  // Add the model's own prediction variance to each measurement's sd^2.
  bool include_model_uncertainty = true;
};

// mu_s and the interval of mu_r consistent with the data there.
struct LocusPoint {
  double mu_s = 0.0;
  double mu_r = 0.0;     // best mu_r at this mu_s
  double mu_r_lo = 0.0;  // consistent interval
  double mu_r_hi = 0.0;
  double chi2 = 0.0;  // chi2 at (mu_s, mu_r)
};

struct Calibration {
  std::size_t n = 0;      // measurements used
  double chi2_min = 0.0;  // best chi2 over the box
  int dof = 0;            // n - identified combinations
  std::vector<LocusPoint> locus;
  bool separable = true;            // the form is speed-part x friction-part
  double friction_factor = 0.0;     // estimated P (separable forms), from the measurements
  double friction_factor_se = 0.0;  // its standard error from the measurement sds
  Range friction_factor_box;        // P reachable inside the searched box
  // The chosen point: at prior_mu_s when it lies on the locus, else the locus point nearest it.
  bool found = false;  // false: no (mu_s, mu_r) in the box is consistent
  bool prior_on_locus = false;
  LocusPoint chosen;
  std::string identifiability;  // in words, for the output
  // What makes this calibration weak, in words (empty: nothing): no degrees of freedom left
  // (e.g. a single measurement: chi2 is 0 by construction and nothing tests the model), or a
  // best chi2/dof above 3 (the data's speed dependence disagrees with the model).
  std::vector<std::string> warnings;
};

// Measurements use froude, aor_deg, sd_deg, drum_diameter_m and covariates; their mu_s, mu_r are
// ignored. Throws std::invalid_argument for no measurements, sd <= 0 or non-finite values.
Calibration calibrate(const Model& model, std::span<const Observation> measured,
                      const CalibrateOptions& options = {});

}  // namespace repose::model
