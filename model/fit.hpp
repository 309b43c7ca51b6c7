// Weighted least-squares (chi-square) fit of any Form by Levenberg-Marquardt on Eigen, with the
// analytic Jacobian from the form, box bounds, fixed parameters and an optional Gaussian prior
// (regularisation toward e.g. the paper's coefficients). Pure function of its inputs;
// thread-safe. Weights are 1/sd^2 of each observation.
#pragma once

#include <Eigen/Dense>

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "model/fitted_model.hpp"
#include "model/form.hpp"
#include "model/observation.hpp"
#include "names/enum_names.hpp"

namespace repose::model {

// Independent Gaussian prior on each parameter: adds ((p - mean)/sd)^2 to the chi-square.
// sd <= 0 or infinite means "no prior on this parameter".
struct Prior {
  std::string name;  // reported in FitStats::prior
  Eigen::VectorXd mean;
  Eigen::VectorXd sd;
};

enum class PriorMode {
  kNever,   // plain chi-square; an ill-posed fit reports it in stats.message
  kAuto,    // add the prior only when the data cannot determine the free parameters
  kAlways,  // always add the prior
};

// The words `repose fit --prior` takes.
inline constexpr names::EnumName<PriorMode> kPriorModeNames[] = {
    {PriorMode::kNever, "never"}, {PriorMode::kAuto, "auto"}, {PriorMode::kAlways, "always"}};
static_assert(names::is_dense(kPriorModeNames));
constexpr std::span<const names::EnumName<PriorMode>> enum_names(PriorMode) {
  return kPriorModeNames;
}

struct FitOptions {
  // Starting values (parameter_count(form) entries); default: default_start(form).
  std::optional<Eigen::VectorXd> start;
  // Names of parameters held at their start value, e.g. {"a","b","c","d","e","f"} to fit only a
  // new term's coefficient.
  std::vector<std::string> fixed;
  // Bounds; default: default_bounds(form).
  std::optional<Eigen::VectorXd> lower, upper;
  PriorMode prior_mode = PriorMode::kAuto;
  std::optional<Prior> prior;  // default: default_prior(form)
  bool scale_stderr = true;    // multiply covariance by chi2/dof when that exceeds 1
  // Every residual is divided by its observation's sd_deg (weight 1/sd^2). false: those sd are
  // relative weights only (all 1 when none was measured), so the covariance is always scaled by
  // chi2/dof.
  bool sd_known = true;
  int max_iterations = 200;
  std::string model_name = "fit";
};

// The paper's printed coefficients for a..f and 0 for every term coefficient.
Eigen::VectorXd default_start(const Form& form);
// Physics bounds: a in (0, 90], b in [-1, 20], c in [0, 10], d in (0, 10], e in (0, 10],
// f in [0, 50]; term coefficients unbounded.
void default_bounds(const Form& form, Eigen::VectorXd* lower, Eigen::VectorXd* upper);
// Prior "paper": mean = paper coefficients with sd = 25 % of each; term coefficients mean 0, sd 1.
Prior default_prior(const Form& form);

// Fits the form to the data. Throws std::invalid_argument for an invalid form, empty data, sd <= 0,
// non-finite values, or option vectors of the wrong size / unknown fixed names.
Model fit(const Form& form, std::span<const Observation> data, const FitOptions& options = {});

}  // namespace repose::model
