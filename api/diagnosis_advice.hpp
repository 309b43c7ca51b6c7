// The closed loop's answer to "how wrong is my model, and what do I do?": the comparison with
// the model that answers predictions (the serving model: its version, its error on the data,
// and how a refit of its free parameters does), and the next step in plain words beside the
// statistics, with the request that takes it. GET /v1/diagnosis and POST /v1/model/extend put
// both in every answer. Stateless; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "model/assessment.hpp"
#include "model/diagnosis.hpp"

namespace repose::api {

// What was diagnosed, against which serving model.
struct DiagnosisSubject {
  std::optional<std::string> dataset;  // a stored dataset's name, or
  std::optional<std::string> results;  // the preset whose stored results were diagnosed
  std::string preset;                  // the preset whose serving model is compared
  std::int64_t serving_version = 0;
  std::string baseline;       // the baseline parameter the diagnosis ran with
  bool one_material = false;  // every row has the same mu_s and mu_r (calibrate can apply)
};

// {"model_version", "preset", "figures": {rmse_deg, cv_rmse_deg, bias_deg, bias_se_deg, chi2,
//  ...}, "refit": null or {"free_parameters", "figures", "cv_gain", "f_p_value", "model"}}
nlohmann::json serving_json(const DiagnosisSubject& subject, const model::Assessment& a);

// {"action": extend | calibrate | refit | none, "advice": words with the numbers, "request":
// {"method", "path", "body"} or null}: extend when the diagnosis accepted effects (calibrate
// first when they only free base parameters, scale or slope, of a one-material dataset). Else,
// when the
// serving model misses the data (a bias beyond twice its standard error, a chi-square beyond
// the stated errors at alpha, or a refit of its free parameters that predicts better by
// cross-validation and passes the F test at alpha): calibrate for a measured dataset of one
// material (its frictions are the first suspect; a refit would change every material's
// predictions), refit when a refit predicts better. Else none (the advice still names a refit
// that predicts better, which POST /v1/model/extend adopts when asked).
nlohmann::json next_step_json(const DiagnosisSubject& subject, const model::DiagnosisReport& rep,
                              const model::Assessment& a, const model::DiagnosisOptions& opt);

}  // namespace repose::api
