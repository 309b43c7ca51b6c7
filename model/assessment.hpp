// How the model that answers predictions (the serving model) does on a measured dataset as it
// is, and how it does with its free parameters refit to the data: the closed loop's comparison
// with that model, so a diagnosis never compares only one refit with another, and the refit
// POST /v1/model/extend can adopt when no effect term is supported. Figures as diagnose()
// computes them (the same folds; every fold refits the refit's parameters). Angles in deg. Pure
// functions; thread-safe; DiagnosisOptions::stop ends them (DiagnosisStopped).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/diagnosis.hpp"

namespace repose::model {

struct RefitAssessment {
  std::vector<std::string> free;  // the parameters refit (those a `refit` baseline frees)
  Model model;                    // the serving model with them refit to the data
  ErrorFigures figures;
  double cv_gain = 0.0;         // 1 - its cross-validated RMSE / the serving model's
  NestedComparison vs_serving;  // the nested F test of the refit against the model as it is
};

struct Assessment {
  // Why the model cannot be compared with the data (it reads a column the dataset lacks), or
  // empty; when set, nothing below is computed.
  std::string unavailable;
  ErrorFigures serving;    // the model as it is: nothing refit, so its CV RMSE is its RMSE
  double bias_se_deg = 0;  // standard error of serving.bias_deg (stated sds, else the scatter)
  // Empty when the data cannot refit anything (as many rows as free parameters, or the fit
  // fails).
  std::optional<RefitAssessment> refit;
};

Assessment assess(const MeasurementSet& set, const Model& serving,
                  const DiagnosisOptions& options = {});

// True when the refit of `a` is worth adopting: it exists and predicts better by
// cross-validation by at least options.min_cv_gain (the closed loop adopts it when no effect was
// accepted).
bool refit_is_better(const Assessment& a, const DiagnosisOptions& options);

}  // namespace repose::model
