// JSON of a closed-loop diagnosis (model::DiagnosisReport), the one document `repose diagnose
// --json` prints and GET /v1/diagnosis answers. Keys tools rely on: n, baseline, before, effects
// (in the order accepted), effect (the first, null when none is accepted), after (with every
// effect), remaining {chi2_dof, p_value, verdict}, outliers [{row, residual_deg, z}],
// candidates (the first step's); before/after carry rmse_deg, cv_rmse_deg (the cross-validated
// RMSE; cv_method says leave-one-out or k-fold), chi2_dof, bias_deg. Stateless; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include "model/diagnosis.hpp"
#include "service/closed_loop/trace.hpp"

namespace repose::service {

nlohmann::json error_figures_to_json(const model::ErrorFigures& e);
nlohmann::json diagnosis_to_json(const model::DiagnosisReport& report,
                                 const model::DiagnosisOptions& options);
// {"variable","preset","term","coefficient","stderr","plant_value","relative_effect",
//  "relative_effect_stderr","runs":[..],"measured":{figures of the baseline with the simulated
//  term, not refit to the measurements}}
nlohmann::json simulated_effect_to_json(const SimulatedEffect& effect);

}  // namespace repose::service
