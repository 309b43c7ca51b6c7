// The process-side inverse of a fitted Model: the rotation speed that gives a target AoR at given
// frictions, or "unreachable" with the AoR range reachable over the speeds searched (the model's
// fitted Froude domain, or 0 < Fr < 1 with extrapolation). Pure function; thread-safe.
#pragma once

#include <string>

#include "model/fitted_model.hpp"
#include "model/observation.hpp"

namespace repose::model {

struct SpeedSolution {
  bool reachable = false;
  double rpm = 0.0;     // when reachable
  double froude = 0.0;  // when reachable
  Range rpm_range;      // speeds searched (the fitted Fr domain, or 0 < Fr < 1 with extrapolation)
  Range aor_range_deg;  // AoR reachable over rpm_range at these frictions
  bool extrapolation = false;  // reachable, but at a point outside the model's fitted domain
  std::string message;
};

// `at` gives mu_s, mu_r, drum_diameter_m and any covariates; its froude is ignored.
SpeedSolution rpm_for_target(const Model& model, const Observation& at, double target_aor_deg,
                             bool allow_extrapolation = false);

}  // namespace repose::model
