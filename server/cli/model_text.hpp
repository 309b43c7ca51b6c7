// A fitted model as `repose fit` prints it: form, coefficients with standard errors (fixed and
// at-bound flags), n, dof, chi2/dof, RMSE, domain, the fit's message and the error it used.
#pragma once

#include <ostream>

#include "model/fitted_model.hpp"

namespace repose::cli {

void print_model_text(std::ostream& o, const model::Model& m);

}  // namespace repose::cli
