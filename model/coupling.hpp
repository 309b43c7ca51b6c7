// Candidate effects in how the model's own inputs act, not new columns: eq. 3 multiplies a speed
// factor (1 + b Fr) shared by every friction with a friction factor P(mu_s, mu_r) shared by every
// speed. These candidates let the speed slope depend on a friction coefficient m (mu_s or mu_r)
// and the friction factor's strength depend on Fr:
//   product(froude,m)          1 + k (Fr m - <Fr m>)
//   interaction(froude,m)      1 + k ((Fr - <Fr>)(m - <m>) - <(Fr - <Fr>)(m - <m>)>)
//   ratio(froude,m+s)          1 + k (Fr / (m + s) - <Fr / (m + s)>), s = 0, 0.05, 0.1, 0.2, 0.5
//   hinge(m)*froude            1 + k max(0, m - m0) (Fr - <Fr>), knee m0 profiled as a hinge's
//   hinge_below(m)*froude      1 + k max(0, m0 - m) (Fr - <Fr>)
//   friction_slope(froude)     f -> f (1 + k (Fr - <Fr>)) in P
// Each is one test (a hinge one per knee) in the diagnosis' family-wise count. Means <.> are
// over the dataset's rows. Pure function; thread-safe.
#pragma once

#include <string>
#include <vector>

#include "model/effects.hpp"
#include "model/measurements.hpp"

namespace repose::model {

// The shifts s of the ratio candidates Fr / (m + s), in units of the friction coefficient.
inline constexpr double kCouplingRatioShifts[] = {0.0, 0.05, 0.1, 0.2, 0.5};

// The coupling candidates for the dataset; `varying` are its varying covariates
// (varying_covariates()): only mu_s and mu_r among them couple, and only when Fr varies too.
std::vector<EffectCandidate> coupling_candidates(const MeasurementSet& set,
                                                 const std::vector<std::string>& varying,
                                                 const CandidateOptions& options);

}  // namespace repose::model
