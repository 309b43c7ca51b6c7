#include "model/diagnosis_cost.hpp"

#include "model/diagnosis_fit.hpp"

namespace repose::model {

DiagnosisCost diagnosis_cost(const MeasurementSet& set, const Baseline& baseline,
                             const DiagnosisOptions& options) {
  CandidateOptions copt = options.candidates;
  copt.baseline_fixed = !baseline.refit || diagnosis_detail::refit_free_parameters(set).empty();
  DiagnosisCost cost;
  cost.rows = set.size();
  for (const EffectCandidate& c : generate_candidates(set, copt, nullptr)) cost.tests += c.tests();
  return cost;
}

}  // namespace repose::model
