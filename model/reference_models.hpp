// The named reference models of the paper (base form, eq. 3):
//   "paper":        the printed coefficients a=19.07, b=0.82, c=0.11, d=0.35, e=0.02, f=1.37.
//   "paper-table4": reproduces Table 4's "fit model" column, which is exactly 35.88 (1 + 0.616 Fr)
//                   at mu_s = 0.8, mu_r = 0.35: c, d, e, f kept as printed, b = 0.616 and
//                   a = 35.88 / P(0.8, 0.35) so that a P = 35.88.
// The two disagree (the printed coefficients do not reproduce the printed table); neither is
// derived from the other. Their covariance is not published: it is the one a 4 x 20 x 20 grid
// (the paper's design) with sd = kPaperNoiseSdDeg on every point would give, and their domain is
// the paper's grid. Thread-safe (returns fresh values).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/fitted_model.hpp"

namespace repose::model {

// Mean of the simulated standard deviations in Table 4 (0.60, 0.29, 0.22, 0.25 deg).
inline constexpr double kPaperNoiseSdDeg = 0.34;

// The printed coefficients a..f.
Eigen::VectorXd paper_coefficients();

// A reference model by name ("paper", "paper-table4"); empty for any other name.
std::optional<Model> reference_model(std::string_view name);
std::vector<std::string> reference_model_names();

}  // namespace repose::model
