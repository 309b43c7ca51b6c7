#include "model/baseline.hpp"

#include "model/diagnosis_fit.hpp"
#include "model/reference_models.hpp"

namespace repose::model {

Baseline refit_baseline() {
  Baseline b;
  b.name = "refit";
  b.model = *reference_model("paper");
  b.model.name = "refit";
  b.refit = true;
  return b;
}

Baseline fixed_baseline(const Model& model) {
  Baseline b;
  b.name = model.name;
  b.model = model;
  b.refit = false;
  return b;
}

Baseline level_baseline(const Model& model) {
  Baseline b;
  b.name = model.name;
  b.model = model;
  b.refit = true;
  b.free = {"a"};
  return b;
}

std::vector<std::string> baseline_free_parameters(const MeasurementSet& set,
                                                  const Baseline& baseline) {
  if (!baseline.refit) return {};
  return baseline.free.empty() ? diagnosis_detail::refit_free_parameters(set) : baseline.free;
}

}  // namespace repose::model
