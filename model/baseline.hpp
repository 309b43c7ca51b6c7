// The baseline a residual diagnosis (diagnosis.hpp) measures a dataset against: a model refit to
// the data (all its identifiable parameters, or only its level), or held fixed. Plain values and
// pure functions; thread-safe.
#pragma once

#include <string>
#include <vector>

#include "model/fitted_model.hpp"
#include "model/measurements.hpp"

namespace repose::model {

struct Baseline {
  std::string name;  // reported as `baseline`
  Model model;       // refit: the starting point and the values of parameters not refit
  bool refit = true;
  // refit: the parameters refit to the data; empty: those the data can determine (`a`, `b` when
  // the speed varies, c..f when mu_s and mu_r both vary enough).
  std::vector<std::string> free;
};

// The parameters a refit baseline refits to this dataset.
std::vector<std::string> baseline_free_parameters(const MeasurementSet& set,
                                                  const Baseline& baseline);

// The default baseline: the base form refit to the data, starting from the paper's coefficients.
Baseline refit_baseline();
// A named reference model or a loaded model held fixed.
Baseline fixed_baseline(const Model& model);
// A model with only its level `a` refit to the data (its shape kept), e.g. another preset's fit.
Baseline level_baseline(const Model& model);

}  // namespace repose::model
