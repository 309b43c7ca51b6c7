// Prediction of the AoR with 95 % intervals from a Model:
//   ci95_deg: interval for the MEAN AoR at the query (delta method, gradient' C gradient),
//   pi95_deg: interval for a NEW observation there (adds Model::residual_sd_deg in quadrature).
// Both use the normal 1.96 factor. `extrapolation` is set when the query lies outside the domain
// the model was fitted on, and `outside_domain` names the inputs that lie outside it. Pure
// functions; thread-safe; no allocation per call inside the domain for forms without
// covariate terms.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "model/fitted_model.hpp"
#include "model/observation.hpp"

namespace repose::model {

inline constexpr double kZ95 = 1.959963984540054;

struct Prediction {
  double aor_deg = 0.0;
  double se_mean_deg = 0.0;  // standard error of the mean prediction
  std::array<double, 2> ci95_deg{};
  std::array<double, 2> pi95_deg{};
  bool extrapolation = false;
  // The inputs outside the fitted domain, when extrapolation: froude, mu_s, mu_r,
  // drum_diameter_m or a covariate's name, in that order (why the flag is set).
  std::vector<std::string> outside_domain;
};

// Uses obs.froude, mu_s, mu_r and any covariates the form's terms need (aor_deg, sd_deg ignored).
Prediction predict(const Model& model, const Observation& query);

// The same for many queries; out.size() must equal queries.size().
void predict_batch(const Model& model, std::span<const Observation> queries,
                   std::span<Prediction> out);

// At and above Fr = 1 the bed centrifuges (it rides round with the wall): no angle of repose.
inline constexpr double kCriticalFroude = 1.0;

// Why `p`, predicted at Froude number `froude`, is not a physical angle of repose: Fr at or
// above kCriticalFroude, or a model value outside (0, 90) deg (the empirical form grows without
// bound far outside its domain). Empty when it is one; then its intervals are clipped to
// [0, 90] deg. Callers refuse the prediction with the reason rather than clamp its value.
std::string physical_check(Prediction* p, double froude);

// True when the query lies outside the model's fitted domain (Fr, mu_s, mu_r, drum diameter,
// covariates used).
bool outside_domain(const Model& model, const Observation& query);
// The variables of the query outside the fitted domain, as Prediction::outside_domain lists them.
std::vector<std::string> outside_domain_variables(const Model& model, const Observation& query);

}  // namespace repose::model
