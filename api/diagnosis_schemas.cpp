// The schemas of the closed-loop bodies (api/diagnosis_json.cpp and api/diagnosis_routes.cpp
// write them). Statistics are null where they cannot be computed (e.g. a failed fit).
#include "api/json_schema.hpp"
#include "api/openapi_schemas.hpp"
#include "engine/drum/spec.hpp"

namespace repose::api {
namespace {

using namespace schema;

Json stat(const std::string& description = {}) {
  return nullable(number(description));
}

Json names(const std::string& description = {}) {
  return array(string(), description);
}

Json error_figures() {
  return object({{"rmse_deg", stat()},
                 {"loo_rmse_deg", stat("cross-validated RMSE")},
                 {"cv_method", string("loo or k-fold(K)")},
                 {"chi2", stat()},
                 {"chi2_dof", stat()},
                 {"chi2_p_value", stat()},
                 {"bias_deg", stat("mean of measured - model")},
                 {"dof", integer()},
                 {"free_parameters", integer()},
                 {"residuals_deg", array(stat(), "measured - model, per row")}});
}

Json evidence() {
  return object({{"f_statistic", stat()},
                 {"p_value", stat()},
                 {"p_value_bonferroni", stat()},
                 {"lr_p_value", stat()},
                 {"delta_bic", stat()},
                 {"delta_bic_penalised", stat()},
                 {"cv_gain", stat("relative drop of the cross-validated RMSE")},
                 {"candidates_tried", integer()},
                 {"clear", boolean("meets every acceptance criterion")},
                 {"failed", string("the criteria it misses, in words")}});
}

Json effect() {
  return object({{"term", string()},
                 {"variables", names()},
                 {"coefficients", map_of(stat())},
                 {"stderr", map_of(stat())},
                 {"evidence", ref("Evidence")}});
}

Json candidate() {
  return object({{"term", string()},
                 {"variables", names()},
                 {"fitted", boolean()},
                 {"loo_rmse_deg", stat()},
                 {"rmse_deg", stat()},
                 {"chi2_dof", stat()},
                 {"coefficient", string()},
                 {"value", stat()},
                 {"stderr", stat()},
                 {"evidence", ref("Evidence")},
                 {"expression", string()}});
}

Json diagnosis() {
  const Json criteria = object({{"alpha", number()},
                                {"min_cv_gain", number()},
                                {"simpler_tolerance", number()},
                                {"rule", string()}});
  return object({{"dataset", string()},
                 {"n", integer()},
                 {"baseline", string()},
                 {"baseline_free", names("parameters refit to the data")},
                 {"before", ref("ErrorFigures")},
                 {"effect", nullable(ref("Effect"))},
                 {"after", ref("ErrorFigures")},
                 {"candidates", array(ref("Candidate"), "ranked, best first")},
                 {"skipped_constant", names("variables constant over the dataset")},
                 {"criteria", criteria},
                 {"verdict", string("the decision in words")},
                 {"model", ref("FittedModel")}});
}

Json dataset_columns() {
  return object({{"covariates", names("numeric columns beyond the model's own")},
                 {"labels", names("text columns")}});
}

}  // namespace

nlohmann::json diagnosis_schemas() {
  return {{"ErrorFigures", error_figures()},
          {"Evidence", evidence()},
          {"Effect", effect()},
          {"Candidate", candidate()},
          {"Diagnosis", diagnosis()},
          {"Extension", object({{"model_version", integer("the new version")},
                                {"extension_id", integer()},
                                {"preset", one_of_strings(engine::preset_names())},
                                {"dataset", string()},
                                {"baseline", string()},
                                {"effect", ref("Effect")},
                                {"before", ref("ErrorFigures")},
                                {"after", ref("ErrorFigures")},
                                {"model", ref("FittedModel")}})},
          {"Dataset", object({{"id", integer()},
                              {"name", string()},
                              {"n", integer("rows")},
                              {"covariates", names()},
                              {"labels", names()},
                              {"created_at", timestamp()}})},
          {"DatasetList",
           object({{"datasets", array(object({{"id", integer()},
                                              {"name", string()},
                                              {"format", one_of_strings({"csv", "json"})},
                                              {"n", integer()},
                                              {"columns", dataset_columns()},
                                              {"created_at", timestamp()}}))}})}};
}

}  // namespace repose::api
