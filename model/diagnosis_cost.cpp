#include "model/diagnosis_cost.hpp"

#include <algorithm>

namespace repose::model {

DiagnosisCost diagnosis_cost(const MeasurementSet& set, const Baseline& baseline,
                             const DiagnosisOptions& options) {
  CandidateOptions copt = options.candidates;
  const std::vector<std::string> free = baseline_free_parameters(set, baseline);
  copt.scale_held = std::find(free.begin(), free.end(), "a") == free.end();
  copt.slope_held = std::find(free.begin(), free.end(), "b") == free.end();
  DiagnosisCost cost;
  cost.rows = set.size();
  for (const EffectCandidate& c : generate_candidates(set, copt, nullptr)) cost.tests += c.tests();
  return cost;
}

}  // namespace repose::model
