// The fitting machinery the diagnosis shares between its steps (internal to diagnosis*.cpp): a
// model to fit (form, free parameters), fitting it to rows, cross-validation folds, and the
// error figures of a fitted model. Angles in degrees. Pure functions; thread-safe.
#pragma once

#include <Eigen/Dense>

#include <span>
#include <stop_token>
#include <string>
#include <vector>

#include "model/diagnosis.hpp"

namespace repose::model::diagnosis_detail {

// One model to fit: form, the parameters left free, whether aor_sd_deg was stated, and the
// diagnosis's stop request (DiagnosisOptions::stop), which every setup extended from it keeps.
struct FitSetup {
  Form form;
  std::vector<std::string> free;
  bool sd_known = true;
  std::stop_token stop;
};

// The parameters of the base form the dataset can determine when the baseline is refit.
std::vector<std::string> refit_free_parameters(const MeasurementSet& set);

// Fits the setup's free parameters to rows from `start`; with none free, the template's numbers
// (zero covariance for an added term). Throws when the fit fails or gives non-finite numbers, and
// DiagnosisStopped before fitting once s.stop is requested (callers that skip a failed fit let
// DiagnosisStopped through).
Model fit_setup(const FitSetup& s, std::span<const Observation> rows, const Model& template_model,
                const Eigen::VectorXd& start);

// Rows of each cross-validation fold: training copies and held-out indices.
struct Folds {
  std::string method;  // "loo" or "k-fold(K)"
  std::vector<std::vector<Observation>> train;
  std::vector<std::vector<std::size_t>> test;
};
Folds make_folds(const std::vector<Observation>& rows, const DiagnosisOptions& opt);

// The model's residual figures on the rows, cross-validation left out (cv_rmse_deg 0).
ErrorFigures fit_figures(const Model& m, const FitSetup& s, const std::vector<Observation>& rows,
                         bool sd_given);
// The cross-validated RMSE: every free parameter refit per fold, the fold predicted (the RMSE on
// all rows when nothing is free).
double cv_rmse(const Model& m, const FitSetup& s, const std::vector<Observation>& rows,
               const Folds& folds);
// Both of the above.
ErrorFigures figures_of(const Model& m, const FitSetup& s, const std::vector<Observation>& rows,
                        bool sd_given, const Folds& folds);

// The setup plus the candidate (its term, or its base parameter set free); *new_start is `start`
// with the new coefficient at 0.
FitSetup extend(const FitSetup& base, const EffectCandidate& c, const Eigen::VectorXd& start,
                Eigen::VectorXd* new_start);

// Three significant digits, for verdicts.
std::string fmt(double v);

}  // namespace repose::model::diagnosis_detail
