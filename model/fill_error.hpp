// The error a fit should weight DEM runs by. A run's own error (aor_sd_deg, from its series'
// autocorrelation) is the error of one fill's mean; runs from different fills at the same inputs
// can scatter more than that (docs/study.md: six `coarse` fills at 20 rpm, chi-square 19.7 on 5
// dof). fill_error() compares such replicate groups (observations at identical mu_s, mu_r,
// froude and drum diameter) with their own errors and, when they disagree (chi-square upper tail
// below kFillErrorAlpha), estimates one pooled fill component, to be added in quadrature to every
// observation's error. Pure functions; thread-safe.
#pragma once

#include <span>
#include <string>

#include "model/fit.hpp"
#include "model/observation.hpp"

namespace repose::model {

inline constexpr double kFillErrorAlpha = 0.05;

struct FillError {
  int groups = 0;          // replicate groups: two or more observations at identical inputs
  int runs = 0;            // observations in them
  int dof = 0;             // runs - groups
  double chi2 = 0.0;       // Cochran's Q: sum of ((x - group's weighted mean) / sd)^2 [-]
  double p_value = 1.0;    // P(chi2 with dof degrees > chi2)
  double fill_sd_deg = 0;  // the component that makes Q equal its dof (Paule-Mandel) [deg]
  bool applied = false;    // p_value < kFillErrorAlpha: fill_sd_deg joins every error
  std::string in_words;    // which error a fit weights by, and why
};

FillError fill_error(std::span<const Observation> data);

// fit() on `data` with every sd_deg widened to sqrt(sd^2 + fill_sd^2) when fill_error(data) is
// applied; the model's stats say which error it used (FitStats::fill_sd_deg, error_model).
Model fit_with_fill_error(const Form& form, std::span<const Observation> data,
                          const FitOptions& options = {});

}  // namespace repose::model
