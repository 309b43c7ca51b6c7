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
                 {"cv_rmse_deg", stat("cross-validated RMSE")},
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
  return object(
      {{"f_statistic", stat()},
       {"p_value", stat()},
       {"p_value_bonferroni", stat()},
       {"lr_p_value", stat()},
       {"delta_bic", stat()},
       {"delta_bic_penalised", stat()},
       {"cv_gain", stat("relative drop of the cross-validated RMSE")},
       {"tests_total", integer("the Bonferroni count: tests of its step and every earlier one (a "
                               "hinge counts each knee)")},
       {"clear", boolean("meets every acceptance criterion")},
       {"fragile", boolean("passed on all rows but not without influential_row")},
       {"influential_row", nullable(integer("1-based row the fragility check dropped"))},
       {"failed", string("the criteria it misses, in words")}});
}

Json x0() {
  return stat("a single-variable term's centre, or a hinge's knee; null for compounds");
}

Json effect() {
  return object(
      {{"step", integer("the step that accepted it, from 1")},
       {"term", string()},
       {"variables", names()},
       {"expression", string()},
       {"x0", x0()},
       {"coefficients", map_of(stat(), "as refit in the final model, with every later effect")},
       {"stderr", map_of(stat())},
       {"cv_rmse_deg", stat("cross-validated RMSE once it was added")},
       {"evidence", ref("Evidence")}});
}

Json remaining() {
  return object(
      {{"chi2_dof", stat("of the final model with the stated aor_sd_deg; null without")},
       {"p_value", stat("P(chi2 > observed) likewise")},
       {"noise", boolean("chi-square not significant and no candidate left passes the F test")},
       {"best_rejected", nullable(string("the last step's best rejected candidate"))},
       {"reason", string("why misfit remains, or why the best was rejected")},
       {"verdict", string("consistent with noise, or misfit remains: <best rejected candidate>")}});
}

Json outlier() {
  return object({{"row", integer("1-based row of the dataset")},
                 {"residual_deg", number("measured - final model")},
                 {"z", number("(residual - median) / (1.4826 MAD)")}});
}

Json step() {
  return object({{"step", integer()},
                 {"tests", integer("tests spent at this step")},
                 {"tests_total", integer("the Bonferroni count so far")},
                 {"start_cv_rmse_deg", stat("the model the step starts from")},
                 {"accepted", nullable(string("the term accepted, or null"))},
                 {"candidates", array(ref("Candidate"), "the ten best")}});
}

Json candidate() {
  return object({{"term", string()},
                 {"variables", names()},
                 {"fitted", boolean()},
                 {"cross_validated", boolean("false: F-test p >= alpha, not cross-validated")},
                 {"cv_rmse_deg", stat()},
                 {"rmse_deg", stat()},
                 {"chi2_dof", stat()},
                 {"coefficient", string()},
                 {"value", stat()},
                 {"stderr", stat()},
                 {"x0", x0()},
                 {"evidence", ref("Evidence")},
                 {"expression", string()}});
}

Json diagnosis() {
  const Json criteria = object({{"alpha", number()},
                                {"min_cv_gain", number()},
                                {"simpler_tolerance", number()},
                                {"max_effects", integer()},
                                {"outlier_z", number()},
                                {"exclude_outliers", boolean()},
                                {"rule", string()}});
  return object({{"dataset", string("the dataset's name, or results:PRESET")},
                 {"results", string("the preset whose stored results were diagnosed")},
                 {"result_ids", array(integer(),
                                      "with results: the stored result of each row, "
                                      "in row order (GET /v1/results ids)")},
                 {"n", integer()},
                 {"baseline", string()},
                 {"baseline_free", names("parameters refit to the data")},
                 {"before", ref("ErrorFigures")},
                 {"effect", nullable(ref("Effect"))},
                 {"effects", array(ref("Effect"), "in the order accepted")},
                 {"after", ref("ErrorFigures")},
                 {"remaining", ref("Remaining")},
                 {"outliers", array(ref("Outlier"), "of the pass over every row")},
                 {"excluded_rows", array(integer(), "rows left out (exclude_outliers)")},
                 {"candidates", array(ref("Candidate"), "the first step's, best first")},
                 {"steps", array(ref("DiagnosisStep"), "the forward selection")},
                 {"skipped_constant", names("variables constant over the dataset")},
                 {"criteria", criteria},
                 {"verdict", string("the decision in words")},
                 {"model", ref("FittedModel")},
                 {"serving", ref("Serving")},
                 {"next_step", ref("NextStep")}},
                {"results", "result_ids"});
}

// api/diagnosis_advice.cpp's serving_json and next_step_json.
Json serving() {
  Json figures = error_figures();
  figures["properties"]["bias_se_deg"] = number("standard error of bias_deg");
  figures["required"].push_back("bias_se_deg");
  const Json refit =
      object({{"free_parameters", names("the parameters refit to the data")},
              {"figures", ref("ErrorFigures")},
              {"cv_gain", stat("1 - its cross-validated RMSE / the serving model's")},
              {"f_p_value", stat("nested F test of the refit against the model as it is")},
              {"model", ref("FittedModel")}});
  return object({{"model_version", integer("the version answering for preset now")},
                 {"preset", one_of_strings(engine::preset_names())},
                 {"figures", nullable(described(figures,
                                                "the model as it is on the data "
                                                "(nothing refit); null when unavailable"))},
                 {"refit", nullable(described(refit, "its free parameters refit to the data"))},
                 {"unavailable", nullable(string("why it cannot be compared with the data"))}});
}

Json next_step() {
  const Json request = object({{"method", string()},
                               {"path", string()},
                               {"body", map_of(Json::object(), "the JSON body to send")}});
  return object({{"action", one_of_strings({"extend", "refit", "calibrate", "none"})},
                 {"advice", string("what to do, in words, with the numbers it rests on")},
                 {"request", nullable(described(request, "the request that takes the step"))}});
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
          {"Remaining", remaining()},
          {"Outlier", outlier()},
          {"DiagnosisStep", step()},
          {"Candidate", candidate()},
          {"Diagnosis", diagnosis()},
          {"Serving", serving()},
          {"NextStep", next_step()},
          {"Extension",
           object({{"model_version", integer("the new version")},
                   {"extension_id", nullable(integer("null for stored results"))},
                   {"preset", one_of_strings(engine::preset_names())},
                   {"dataset", string()},
                   {"results", string("the preset whose results were used")},
                   {"baseline", string()},
                   {"adopted", one_of_strings({"effects", "refit"}, "what became the new version")},
                   {"serving", ref("Serving")},
                   {"note", string("what replaces an adopted refit")},
                   {"effect", nullable(ref("Effect"))},
                   {"effects", array(ref("Effect"), "in the order accepted")},
                   {"before", ref("ErrorFigures")},
                   {"after", ref("ErrorFigures")},
                   {"remaining", ref("Remaining")},
                   {"outliers", array(ref("Outlier"))},
                   {"excluded_rows", array(integer())},
                   {"model", ref("FittedModel")}},
                  {"results", "note"})},
          {"Dataset", object({{"id", integer()},
                              {"name", string()},
                              {"n", integer("rows")},
                              {"covariates", names()},
                              {"labels", names()},
                              {"created_at", timestamp()}})},
          {"DatasetRows",
           object({{"name", string()},
                   {"n", integer("rows")},
                   {"covariates", names()},
                   {"columns", map_of(array(number()),
                                      "aor_deg, froude, rpm, mu_s, mu_r, drum_diameter_m, "
                                      "aor_sd_deg when given, then every covariate; one value "
                                      "per row")},
                   {"labels", map_of(array(string()), "each text column, one value per row")}})},
          {"DatasetDeleted", object({{"name", string()}, {"deleted", boolean()}})},
          {"DatasetList",
           object({{"datasets", array(object({{"id", integer()},
                                              {"name", string()},
                                              {"format", one_of_strings({"csv", "json"})},
                                              {"n", integer()},
                                              {"columns", dataset_columns()},
                                              {"created_at", timestamp()}}))}})}};
}

}  // namespace repose::api
