// Candidate effects a model may lack, generated from the columns of a measured dataset: each
// varying covariate as a multiplicative term (1 + k (x - x0)), a curvature in Fr and in every
// covariate (1 + k (x - x0)^2), compound effects of two covariates, the product x*y and both
// ratios x/y and y/x, centred on their dataset means, (1 + k (x y - <x y>)),
// (1 + k (x / y - <x / y>)), so that a compound cannot pass for a level shift, and hinges
// (1 + k max(0, x - x0)) and their mirrors (1 + k max(0, x0 - x)) in Fr and every covariate,
// whose knee x0 is profiled over the data's 10th..90th percentiles. Against a baseline that holds
// `a` a free scale `a` is a candidate, and against one that holds `b` a free speed slope `b`. Couplings of the model's own inputs (a speed factor that depends on mu_s or mu_r, a friction
// factor that depends on Fr) come from coupling.hpp. Pure functions; thread-safe.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model/form.hpp"
#include "model/measurements.hpp"

namespace repose::model {

struct EffectCandidate {
  std::string term;                    // stable id: "linear(x)", "square(x)", "product(x,y)",
                                       // "ratio(x,y)", "hinge(x)", "hinge_below(x)", "scale",
                                       // "slope(froude)"
  std::vector<std::string> variables;  // the column names involved (speed is "froude")
  // Either a term added to the baseline form, or a base parameter set free ("a" or "b").
  bool adds_term = true;
  Term form_term;
  std::string free_parameter;
  int complexity = 1;  // variables, plus one for a profiled knee (1 for scale): simpler wins ties
  // Hinges: the knees x0 to profile (form_term.x0 is set to the best); each one is a test.
  std::vector<double> knees;

  // Tests this candidate spends in the family-wise bound: one, or one per knee.
  std::size_t tests() const { return knees.empty() ? 1 : knees.size(); }
};

struct CandidateOptions {
  // The baseline holds `a` (resp. `b`) at its value (paper, a file, another preset's shape), so
  // freeing it is a candidate: "scale" (resp. "slope(froude)").
  bool scale_held = false;
  bool slope_held = false;
  bool compounds = true;        // products and ratios of covariate pairs
  bool hinges = true;           // hinges and their mirrors in Fr and every covariate
  bool couplings = true;        // speed x friction couplings (coupling.hpp)
  std::vector<std::string> only_covariates;  // non-empty: restrict covariates to these names
};

// Names of the dataset's variables that can carry an effect: covariates (and mu_s, mu_r,
// drum_diameter_m) that vary; constant ones are listed in *skipped_constant.
std::vector<std::string> varying_covariates(const MeasurementSet& set,
                                            const CandidateOptions& options,
                                            std::vector<std::string>* skipped_constant);

// The knees a hinge (above = true) or its mirror in these values is profiled over: the 10th,
// 20th, ..., 90th percentiles that leave at least two rows on the active side, ascending.
std::vector<double> hinge_knees(std::vector<double> values, bool above);

// The candidate's factor in words, e.g. "(1 + k_humidity*(humidity - 50.2))" or "a refit".
std::string expression(const EffectCandidate& candidate);

// All candidates for the dataset, in a fixed order (singles, then froude, then squares, compounds,
// hinges and couplings). Centres (x0) are the dataset means; a square or hinge needs three distinct values of
// its variable, and each knee two rows on the hinge's active side. Throws MeasurementError when
// only_covariates names a column that is missing or constant.
std::vector<EffectCandidate> generate_candidates(const MeasurementSet& set,
                                                 const CandidateOptions& options,
                                                 std::vector<std::string>* skipped_constant);

}  // namespace repose::model
