// One step of the diagnosis' forward selection (internal to diagnosis*.cpp): every remaining
// candidate fitted as the current model plus one coefficient (a hinge at each of its knees, the
// best kept), judged against the current model with the sequence's Bonferroni count, ranked by
// cross-validated RMSE, and the pick checked for fragility. Pure function; thread-safe.
#pragma once

#include <cstddef>
#include <vector>

#include "model/diagnosis_fit.hpp"

namespace repose::model::diagnosis_detail {

// The model a step starts from.
struct StepStart {
  const std::vector<Observation>& rows;
  bool sd_given;
  const FitSetup& setup;
  const Model& model;
  const ErrorFigures& figures;
  const Folds& folds;
  std::size_t tests_before;  // tests the earlier steps spent
};

// `candidates` are those not yet in the model. The result's accepted candidate (if any) passed
// every guard on all rows and without its most influential row.
DiagnosisStep run_step(const StepStart& start, const std::vector<EffectCandidate>& candidates,
                       const DiagnosisOptions& options);

}  // namespace repose::model::diagnosis_detail
