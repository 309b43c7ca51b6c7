#include "api/diagnosis_params.hpp"

#include "api/presets.hpp"
#include "model/diagnosis.hpp"
#include "model/reference_models.hpp"
#include "service/diagnose.hpp"
#include "quantities/input_ranges.hpp"

namespace repose::api {

const ParamDoc& dataset_param() {
  static const ParamDoc p{.name = "dataset",
                          .description = "a stored dataset's name (this or results is required)"};
  return p;
}
// A preset's stored simulation results as the data (service/results_dataset.hpp).
const ParamDoc& results_param() {
  static const ParamDoc p = [] {
    ParamDoc d = preset_param_doc(
        "diagnose the stored results of this preset instead of a dataset: the model's own "
        "simulations as the data",
        std::nullopt);
    d.name = "results";
    return d;
  }();
  return p;
}
const ParamDoc& baseline_param() {
  static const ParamDoc p{.name = "baseline",
                          .description =
                              "the model the residuals are taken from: current (default: the "
                              "model the preset answers predictions with, held fixed), refit "
                              "(the base form refit to the data), or a reference model held "
                              "fixed. Every answer also compares the data with the serving "
                              "model (serving) whatever the baseline",
                          .values = service::baseline_names(),
                          .fallback = "current"};
  return p;
}
const ParamDoc& allow_refit_field() {
  static const ParamDoc p{.name = "allow_refit",
                          .type = ParamType::kBoolean,
                          .description =
                              "when no effect is accepted, adopt a refit of the serving model's "
                              "free parameters to the data if it predicts better by "
                              "cross-validation (false: 422 no_effect instead)",
                          .fallback = true};
  return p;
}
const ParamDoc& diagnosis_preset_param() {
  static const ParamDoc p = preset_param_doc(
      "the preset `current` means, and the one an extension is stored for", PresetUse::kModel);
  return p;
}
const ParamDoc& alpha_param() {
  static const ParamDoc p = [] {
    ParamDoc d = quantity_param(quantities::kAlpha, false);
    d.fallback = model::DiagnosisOptions{}.alpha;
    return d;
  }();
  return p;
}
const ParamDoc& exclude_outliers_param() {
  static const ParamDoc p{.name = "exclude_outliers",
                          .type = ParamType::kBoolean,
                          .description =
                              "diagnose again without the rows whose residual from the final "
                              "model lies beyond 4 robust standard deviations (listed in "
                              "outliers, their rows in excluded_rows)",
                          .fallback = model::DiagnosisOptions{}.exclude_outliers};
  return p;
}
const std::vector<ParamDoc>& diagnosis_fields() {
  static const std::vector<ParamDoc> q = {dataset_param(),  results_param(),
                                          baseline_param(), diagnosis_preset_param(),
                                          alpha_param(),    exclude_outliers_param()};
  return q;
}

}  // namespace repose::api
