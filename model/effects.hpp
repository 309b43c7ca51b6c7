// Candidate effects a model may lack, generated from the columns of a measured dataset: each
// varying covariate as a multiplicative term (1 + k (x - x0)), a nonlinearity in Fr
// (1 + k (Fr - Fr0)^2), and compound effects of two covariates, the product x*y and both ratios
// x/y and y/x, centred on their dataset means, (1 + k (x y - <x y>)), (1 + k (x / y - <x / y>)),
// so that a compound cannot pass for a level shift. Against a fixed baseline (no free parameters)
// two more corrections are candidates: a free scale `a` and a free speed slope `b`. Pure functions;
// thread-safe.
#pragma once

#include <string>
#include <vector>

#include "model/form.hpp"
#include "model/measurements.hpp"

namespace repose::model {

struct EffectCandidate {
  std::string term;                    // stable id: "linear(x)", "square(froude)",
                                       // "product(x,y)", "ratio(x,y)", "scale", "slope(froude)"
  std::vector<std::string> variables;  // the column names involved (speed is "froude")
  // Either a term added to the baseline form, or a base parameter set free ("a" or "b").
  bool adds_term = true;
  Term form_term;
  std::string free_parameter;
  int complexity = 1;  // number of variables (1 for scale): simpler wins ties
};

struct CandidateOptions {
  bool baseline_fixed = false;  // true: the baseline has no free parameters (paper, a file)
  bool compounds = true;        // products and ratios of covariate pairs
  std::vector<std::string> only_covariates;  // non-empty: restrict covariates to these names
};

// Names of the dataset's variables that can carry an effect: covariates (and mu_s, mu_r,
// drum_diameter_m) that vary; constant ones are listed in *skipped_constant.
std::vector<std::string> varying_covariates(const MeasurementSet& set,
                                            const CandidateOptions& options,
                                            std::vector<std::string>* skipped_constant);

// The candidate's factor in words, e.g. "(1 + k_humidity*(humidity - 50.2))" or "a refit".
std::string expression(const EffectCandidate& candidate);

// All candidates for the dataset, in a fixed order (singles, then froude, then compounds).
// Centres (x0) are the dataset means. Throws MeasurementError when only_covariates names a
// column that is missing or constant.
std::vector<EffectCandidate> generate_candidates(const MeasurementSet& set,
                                                 const CandidateOptions& options,
                                                 std::vector<std::string>* skipped_constant);

}  // namespace repose::model
