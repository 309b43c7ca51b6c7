// A model ready to predict with: its form, parameter values, parameter covariance, the domain it
// was fitted on, and the fit statistics. Produced by fit() (fit.hpp) or by the named reference
// models (reference_models.hpp); stored as JSON (model_json.hpp). Plain value; thread-safe to
// share.
#pragma once

#include <Eigen/Dense>

#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "model/form.hpp"

namespace repose::model {

struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool contains(double v, double rel_tol = 1e-9) const {
    const double slack = rel_tol * (1.0 + (hi > lo ? hi - lo : 0.0));
    return v >= lo - slack && v <= hi + slack;
  }
};

// The ranges the data spanned. Covariates: every numeric covariate present in all observations.
struct Domain {
  Range froude, mu_s, mu_r, drum_diameter_m;
  std::map<std::string, Range, std::less<>> covariates;
};

struct FitStats {
  std::size_t n = 0;           // observations used
  int dof = 0;                 // n - free parameters (may be <= 0 when regularised)
  double chi2 = 0.0;           // sum ((y - model)/sd)^2 over the data (prior excluded)
  double chi2_dof = 0.0;       // chi2 / dof; NaN when dof <= 0
  double rmse_deg = 0.0;       // sqrt(mean (y - model)^2)
  bool stderr_scaled = false;  // covariance multiplied by chi2_dof (done when it exceeds 1)
  bool weighted = true;        // false: no sd given, unit weights, covariance scaled by chi2_dof
  bool regularised = false;    // a Gaussian prior was added to the chi-square
  std::string prior;           // name of the prior used, e.g. "paper" (empty when none)
  bool converged = false;
  int iterations = 0;
  std::string message;  // convergence / warnings in words
  // The error each observation was weighted by (model/fill_error.hpp): the fill-to-fill sd added
  // in quadrature to every stated error [deg] (0: the stated errors alone), and why, in words.
  double fill_sd_deg = 0.0;
  std::string error_model;
};

// One body of runs a model rests on: a preset (fidelity) and how many of its runs, in the role
// they play ("fit": the model is fitted to them; "shape" and "correction": a bridge, bridge.hpp).
struct Basis {
  std::string preset;
  std::size_t runs = 0;
  std::string role;
};

struct Model {
  std::string name;  // "paper", "paper-table4", "fit", a file name, ...
  Form form;
  Eigen::VectorXd params;      // parameter_count(form) values, order of parameter_names(form)
  Eigen::MatrixXd covariance;  // parameter covariance (deg^2 for a); zero rows/cols for fixed ones
  std::vector<bool> fixed;     // parameters held fixed in the fit
  std::vector<bool> at_bound;  // parameters that ended on a bound
  double residual_sd_deg = 0;  // scatter of a new observation about the mean (for pi95_deg)
  Domain domain;
  FitStats stats;
  std::string provenance;  // how the numbers came about, in words
  std::vector<Basis> rests_on;  // the runs behind it, by preset (empty: not recorded, e.g. paper)

  // Standard error of each parameter: sqrt(diag(covariance)).
  Eigen::VectorXd std_errors() const { return covariance.diagonal().cwiseMax(0.0).cwiseSqrt(); }
  double param(std::string_view pname) const;  // throws std::out_of_range for an unknown name
};

// The domain spanned by a set of observations.
Domain domain_of(std::span<const Observation> data);

}  // namespace repose::model
