// Carrying a closed-loop extension (the base form plus effect terms fitted to measurements) onto
// a new fit of the base form, so that new simulation results update an extended model instead of
// being ignored or dropping the extension. Pure functions; thread-safe.
#pragma once

#include "model/fitted_model.hpp"

namespace repose::model {

// The extended model's form with the base parameters a..f (values and covariance) of base_fit
// and the extra terms' coefficients (values and covariance) of extended; the two blocks are taken
// as independent. Domain: base_fit's, plus extended's covariate ranges. Statistics are
// base_fit's; the scatter of a new observation is the larger of the two. Throws
// std::invalid_argument when base_fit has extra terms or extended has none.
Model carry_extension(const Model& base_fit, const Model& extended);

// True when every extra term reads only variables a simulation result carries (froude, rpm,
// mu_s, mu_r, drum_diameter_m): such a form is refitted to new results as a whole instead.
bool reads_only_results(const Form& form);

}  // namespace repose::model
