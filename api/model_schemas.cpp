// The schemas of the model and prediction bodies (model/model_json.cpp's model_to_json and
// form_to_json, api/model_routes.cpp's writers).
#include "api/json_schema.hpp"
#include "api/openapi_schemas.hpp"
#include "engine/drum/spec.hpp"

namespace repose::api {
namespace {

using namespace schema;

Json preset() {
  return one_of_strings(engine::preset_names());
}

Json range(const std::string& description = {}) {
  return pair(number(), description.empty() ? "[lo, hi]" : description);
}

Json form() {
  const Json term = object(
      {{"coefficient", string("its coefficient's name")},
       {"kind", one_of_strings({"linear", "square", "product", "ratio", "hinge", "hinge_below",
                                "hinge_product", "hinge_below_product", "friction_slope"})},
       {"x", string("the variable it reads")},
       {"x0", number("the centre, or a hinge's knee")},
       {"y", string()},
       {"y0", number()},
       {"offset", number()}},
      {"y", "y0", "offset"});
  return object({{"name", string()},
                 {"version", integer()},
                 {"expression", string("the whole form in words")},
                 {"parameters", array(string(), "coefficient names, in order")},
                 {"terms", array(term, "terms beyond the base form (covariate effects)")}});
}

// model::model_to_json.
Json fitted_model() {
  const Json domain = object({{"froude", range()},
                              {"mu_s", range()},
                              {"mu_r", range()},
                              {"drum_diameter_m", range()},
                              {"covariates", map_of(range())}});
  return object(
      {{"model", string("its name")},
       {"form", ref("Form")},
       {"coefficients", map_of(number())},
       {"stderr", map_of(nullable(number()))},
       {"covariance", array(array(nullable(number())), "of the coefficients, in form order")},
       {"fixed", array(string(), "coefficients held fixed")},
       {"at_bound", array(string(), "coefficients that ended at a bound")},
       {"n", integer("observations fitted")},
       {"dof", integer()},
       {"chi2", nullable(number())},
       {"chi2_dof", nullable(number())},
       {"rmse_deg", nullable(number())},
       {"residual_sd_deg", nullable(number())},
       {"stderr_scaled", boolean()},
       {"weighted", boolean()},
       {"regularised", boolean()},
       {"prior", string()},
       {"converged", boolean()},
       {"iterations", integer()},
       {"message", string()},
       {"fill_sd_deg",
        number("the fill-to-fill sd added in quadrature to every run's error (0: none)")},
       {"error_model", string("which error the fit weighted by, and why")},
       {"domain", described(domain, "the ranges it was fitted over")},
       {"provenance", string()},
       {"rests_on",
        array(object({{"preset", string()},
                      {"runs", integer()},
                      {"role", string("fit: fitted to them; shape and correction: a bridge "
                                      "from a cheaper preset (its shape, corrected on these)")}}),
              "the runs behind the model, by preset")}});
}

Json constant(Json value, const std::string& description = {}) {
  Json s = {{"const", std::move(value)}};
  if (!description.empty()) s["description"] = description;
  return s;
}

// fitted_model() plus what GET /v1/model adds.
Json active_model() {
  Json s = fitted_model();
  s["properties"]["version"] = integer("0: the built-in paper model");
  s["properties"]["preset"] = described(preset(), "the preset asked for");
  s["properties"]["fitted_preset"] =
      nullable(described(preset(), "the preset this version was fitted for; null for version 0"));
  s["properties"]["reference"] = boolean("version 0, the paper's reference model");
  s["properties"]["served_by"] = string("which version answers for preset, in words");
  s["properties"]["fitted_at"] = nullable(timestamp());
  for (const char* k :
       {"version", "preset", "fitted_preset", "reference", "served_by", "fitted_at"})
    s["required"].push_back(k);
  return s;
}

Json versions() {
  const Json reference =
      object({{"version", constant(0)},
              {"preset", constant(nullptr, "serves every preset without a fit of its own")},
              {"reference", constant(true)},
              {"form", string()},
              {"model", string()},
              {"n", integer("the paper grid its covariance assumes, as GET /v1/model says")},
              {"chi2_dof", {{"type", "null"}}},
              {"fitted_at", {{"type", "null"}}}});
  Json id = integer();
  id["minimum"] = 1;
  const Json fitted = object({{"version", id},
                              {"preset", preset()},
                              {"reference", constant(false)},
                              {"form", string()},
                              {"model", nullable(string("its name"))},
                              {"coefficients", map_of(number())},
                              {"n", integer()},
                              {"chi2_dof", nullable(number())},
                              {"result_ids", array(integer())},
                              {"fitted_at", timestamp()}});
  return object({{"versions", array({{"oneOf", {reference, fitted}}})}});
}

// What a prediction at another drum or particle size rests on (service/scale_up.hpp).
Json scale_up() {
  return described(
      object({{"basis", one_of_strings({"froude_similarity"})},
              {"extrapolated", array(one_of_strings({"drum_diameter_m", "d_over_d50"}),
                                     "the scaled quantities outside the model's runs")},
              {"model_drum_diameter_m", number("the model's drum nearest the query's, m")},
              {"diameter_ratio", number("D / model_drum_diameter_m")},
              {"model_drum_rpm", number("the speed with the same Fr in the model's drum, rpm")},
              {"model_d_over_d50", number("the model's runs' drum-to-particle ratio D/d50")},
              {"d_over_d50", nullable(number("D / particle_d50_m, when that is given"))},
              {"warning", nullable(string("what the prediction assumes, in words"))}}),
      "null when the drum is the model's and no particle_d50_m is given; else eq. 3 read at "
      "the query's Fr (Froude similarity) and how far the drum and D/d50 lie from the runs'");
}

std::vector<std::pair<std::string, Json>> prediction_fields() {
  return {{"aor_deg", number("predicted mean dynamic AoR, deg")},
          {"ci95_deg", range("95 % interval of the mean")},
          {"pi95_deg", range("95 % interval of one new observation")},
          {"se_mean_deg", number("standard error of the mean")},
          {"froude", number("Fr = sqrt(w^2 D / 2 g)")},
          {"drum_diameter_m", number("the drum it is for")},
          {"extrapolation", boolean("outside the model's fitted domain")},
          {"outside_domain", array(string(),
                                   "the inputs outside the fitted domain (froude, mu_s, mu_r, "
                                   "drum_diameter_m or a covariate): why extrapolation is set")},
          {"scale_up", nullable(scale_up())}};
}

Json prediction() {
  auto fields = prediction_fields();
  fields.push_back({"model_version", integer()});
  fields.push_back({"preset", preset()});
  return object(fields);
}

Json speed_solution() {
  return object({{"reachable", boolean("some speed in rpm_range gives the target")},
                 {"rpm", nullable(number("the speed, when reachable"))},
                 {"froude", nullable(number("its Froude number, when reachable"))},
                 {"rpm_range", range("the speeds searched")},
                 {"aor_range_deg", range("the AoR reachable over rpm_range")},
                 {"extrapolation", boolean("the answer lies outside the model's fitted domain")},
                 {"message", string()},
                 {"drum_diameter_m", number()},
                 {"model_version", integer()},
                 {"preset", preset()}});
}

Json calibration() {
  const Json point = object({{"mu_s", number()},
                             {"mu_r", number()},
                             {"mu_r_lo", number()},
                             {"mu_r_hi", number()},
                             {"chi2", nullable(number())}});
  return object({{"model_version", integer()},
                 {"preset", preset()},
                 {"n", integer("measurements used")},
                 {"chi2_min", nullable(number())},
                 {"dof", integer()},
                 {"separable", boolean("the form is a speed part times a friction part")},
                 {"friction_factor", nullable(number())},
                 {"friction_factor_se", nullable(number())},
                 {"found", boolean("some (mu_s, mu_r) in the searched box is consistent")},
                 {"prior_on_locus", boolean()},
                 {"identifiability", string()},
                 {"locus", array(point, "the (mu_s, mu_r) consistent with the measurements")},
                 {"chosen", nullable(point)},
                 {"warnings", array(string(), "what makes this calibration weak, in words")},
                 {"dataset", nullable(string("the stored dataset calibrated from"))}});
}

}  // namespace

nlohmann::json model_schemas() {
  return {{"Form", form()},
          {"FittedModel", fitted_model()},
          {"Model", active_model()},
          {"ModelVersions", versions()},
          {"Prediction", prediction()},
          {"BatchPrediction",
           object({{"model_version", integer()},
                   {"preset", preset()},
                   {"n", integer("points posted")},
                   {"n_failed", integer("points answered with an error")},
                   {"predictions",
                    array({{"oneOf",
                            {object(prediction_fields()),
                             described(ref("Error"),
                                       "why this point has no prediction (field: points[i].x)")}}},
                          "one per point, in the order posted")}})},
          {"SpeedSolution", speed_solution()},
          {"Calibration", calibration()}};
}

}  // namespace repose::api
