// JSON conversion of model values (nlohmann): forms, fitted models and predictions, so stored
// models stay readable and the CLI and HTTP API print the same documents. No file I/O.
// from_json functions throw std::invalid_argument naming the offending field.
#pragma once

#include <nlohmann/json.hpp>

#include "model/fitted_model.hpp"
#include "model/form.hpp"
#include "model/invert.hpp"
#include "model/predict.hpp"

namespace repose::model {

// {"name","version","expression","parameters":[..],"terms":[{"coefficient","kind",
//  "x","x0","y","y0","offset"}]}; kind is "linear" | "square" | "product" | "ratio" | "hinge" |
//  "hinge_below" | "hinge_product" | "hinge_below_product" | "friction_slope" | "offset" (x0 is
//  a hinge's knee; an offset has no x); y, y0 and offset only for the two-variable kinds.
nlohmann::json form_to_json(const Form& form);
Form form_from_json(const nlohmann::json& j);

// {"model","form","coefficients":{name:value},"stderr":{name:value},"covariance":[[..]],
//  "fixed":[names],"at_bound":[names],"chi2_dof","chi2","dof","rmse_deg","n","residual_sd_deg",
//  "stderr_scaled","weighted","regularised","prior","converged","iterations","message",
//  "domain":{"froude":[lo,hi],"mu_s":[..],"mu_r":[..],"drum_diameter_m":[..],"covariates":{..}},
//  "provenance","rests_on":[{"preset","runs","role"}]}. chi2_dof is null when undefined.
nlohmann::json model_to_json(const Model& model);
Model model_from_json(const nlohmann::json& j);

// {"aor_deg","se_mean_deg","ci95_deg":[lo,hi],"pi95_deg":[lo,hi],"extrapolation"}
nlohmann::json prediction_to_json(const Prediction& p);

// {"n","chi2_min","dof","separable","found","friction_factor":{"value","se","box":[lo,hi]},
//  "chosen":{"mu_s","mu_r","mu_r_ci95":[lo,hi],"prior_mu_s","prior_on_locus"},
//  "locus":[{"mu_s","mu_r","mu_r_lo","mu_r_hi"}],"identifiability"}. Unknown values are null.
nlohmann::json calibration_to_json(const Calibration& c, double prior_mu_s);

// {"reachable","rpm","froude" (null when unreachable),"rpm_range":[lo,hi],
//  "aor_range_deg":[lo,hi],"message"}
nlohmann::json speed_solution_to_json(const SpeedSolution& s);

}  // namespace repose::model
