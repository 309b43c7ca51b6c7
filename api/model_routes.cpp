#include "api/model_routes.hpp"

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>

#include "api/error.hpp"
#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/model_params.hpp"
#include "api/prediction_limits.hpp"
#include "api/presets.hpp"
#include "api/query.hpp"
#include "engine/drum/spec.hpp"
#include "model/invert.hpp"
#include "model/model_json.hpp"
#include "model/predict.hpp"

namespace repose::api {
namespace {

// The hot path: formatted directly, no JSON tree.
std::string prediction_body(const model::Prediction& p, const model::Observation& q,
                            std::int64_t version, const std::string& preset) {
  char buffer[448];
  const int n = std::snprintf(
      buffer, sizeof buffer,
      "{\"aor_deg\":%.10g,\"ci95_deg\":[%.10g,%.10g],\"pi95_deg\":[%.10g,%.10g],"
      "\"se_mean_deg\":%.6g,\"froude\":%.10g,\"drum_diameter_m\":%.10g,\"model_version\":%lld,"
      "\"preset\":\"%s\",\"extrapolation\":%s}",
      p.aor_deg, p.ci95_deg[0], p.ci95_deg[1], p.pi95_deg[0], p.pi95_deg[1], p.se_mean_deg,
      q.froude, q.drum_diameter_m, static_cast<long long>(version), preset.c_str(),
      p.extrapolation ? "true" : "false");
  return std::string(buffer, static_cast<std::size_t>(n));
}

Response get_predict(ServiceContext& ctx, const Request& request) {
  const auto [active, preset] = query_model(ctx, request);
  const auto covariates = covariate_names(active->model);
  check_query_params(request, predict_query(), covariates);
  const double mu_s = param_double(request, mu_s_param());
  const double mu_r = param_double(request, mu_r_param());
  const double rpm = param_double(request, rpm_param());
  const double d =
      param_optional_double(request, diameter_param()).value_or(preset_diameter(preset));
  auto q = query_point(mu_s, mu_r, rpm, d);
  read_query_covariates(request, covariates, &q);
  model::Prediction p = model::predict(active->model, q);
  if (const std::string why = model::physical_check(&p, q.froude); !why.empty()) {
    throw ApiError(422, "not_physical", why, "rpm");
  }
  Response r;
  r.body = prediction_body(p, q, active->version, preset);
  return r;
}

Response post_predict(ServiceContext& ctx, const Request& request) {
  const nlohmann::json body = parse_json_object(request.body);
  check_keys(body, {preset_param().name, version_param().name, "points"});
  const auto [active, preset] = body_model(ctx, body);
  auto it = body.find("points");
  if (it == body.end() || !it->is_array()) {
    throw ApiError(400, "bad_request", "points must be an array of {mu_s, mu_r, rpm}", "points");
  }
  if (it->size() > kMaxBatchPoints) {
    throw ApiError(422, "out_of_range",
                   "points may hold at most " + std::to_string(kMaxBatchPoints) + " entries",
                   "points");
  }
  const double default_d = preset_diameter(preset);
  const auto covariates = covariate_names(active->model);
  std::set<std::string> allowed(covariates.begin(), covariates.end());
  for (const ParamDoc* f : {&mu_s_param(), &mu_r_param(), &rpm_param(), &diameter_param()})
    allowed.insert(f->name);
  std::vector<model::Observation> queries;
  for (std::size_t i = 0; i < it->size(); ++i) {
    const auto& p = (*it)[i];
    const std::string where = "points[" + std::to_string(i) + "].";
    if (!p.is_object()) throw ApiError(400, "bad_request", where + " must be an object", "points");
    check_keys(p, allowed, where);
    queries.push_back(
        query_point(json_double(p, mu_s_param(), where), json_double(p, mu_r_param(), where),
                    json_double(p, rpm_param(), where),
                    json_optional_double(p, diameter_param(), where).value_or(default_d)));
    const ParamDoc& range = covariates_param();
    for (const auto& name : covariates) {
      queries.back().covariates[name] = json_double(p, name, *range.min, *range.max, where);
    }
  }
  std::vector<model::Prediction> out(queries.size());
  model::predict_batch(active->model, queries, out);
  nlohmann::json predictions = nlohmann::json::array();
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (const std::string why = model::physical_check(&out[i], queries[i].froude); !why.empty()) {
      const std::string field = "points[" + std::to_string(i) + "].rpm";
      throw ApiError(422, "not_physical", field + ": " + why, field);
    }
    nlohmann::json one = model::prediction_to_json(out[i]);
    one["froude"] = queries[i].froude;
    one["drum_diameter_m"] = queries[i].drum_diameter_m;
    predictions.push_back(one);
  }
  return json_response(
      200, {{"model_version", active->version}, {"preset", preset}, {"predictions", predictions}});
}

// Ends of searched ranges to 9 significant digits: 5, not 4.999999999999999.
double rounded(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return std::strtod(text, nullptr);
}

Response get_predict_rpm(ServiceContext& ctx, const Request& request) {
  const auto [active, preset] = query_model(ctx, request);
  const auto covariates = covariate_names(active->model);
  check_query_params(request, predict_rpm_query(), covariates);
  const double mu_s = param_double(request, mu_s_param());
  const double mu_r = param_double(request, mu_r_param());
  const double aor = param_double(request, aor_param());
  const double d =
      param_optional_double(request, diameter_param()).value_or(preset_diameter(preset));
  const bool extrapolate = param_bool(request, extrapolate_param());
  auto at = query_point(mu_s, mu_r, 1.0, d);
  read_query_covariates(request, covariates, &at);
  const auto s = model::rpm_for_target(active->model, at, aor, extrapolate);
  nlohmann::json out = {
      {"reachable", s.reachable},
      {"rpm_range", {rounded(s.rpm_range.lo), rounded(s.rpm_range.hi)}},
      {"aor_range_deg", {rounded(s.aor_range_deg.lo), rounded(s.aor_range_deg.hi)}},
      {"extrapolation", s.extrapolation},
      {"message", s.message},
      {"drum_diameter_m", d},
      {"model_version", active->version},
      {"preset", preset}};
  out["rpm"] = s.reachable ? nlohmann::json(s.rpm) : nlohmann::json(nullptr);
  out["froude"] = s.reachable ? nlohmann::json(s.froude) : nlohmann::json(nullptr);
  return json_response(200, out);
}

nlohmann::json locus_point_json(const model::LocusPoint& p) {
  return {{"mu_s", p.mu_s},
          {"mu_r", p.mu_r},
          {"mu_r_lo", p.mu_r_lo},
          {"mu_r_hi", p.mu_r_hi},
          {"chi2", p.chi2}};
}

Response post_calibrate(ServiceContext& ctx, const Request& request) {
  const nlohmann::json body = parse_json_object(request.body);
  check_keys(body, {preset_param().name, version_param().name, "measurements",
                    calibrate_diameter_field().name, prior_field().name});
  const auto [active, preset] = body_model(ctx, body);
  const double d =
      json_optional_double(body, calibrate_diameter_field()).value_or(preset_diameter(preset));
  model::CalibrateOptions options;
  options.prior_mu_s =
      json_optional_double(body, prior_field()).value_or(prior_field().fallback.get<double>());
  auto it = body.find("measurements");
  if (it == body.end() || !it->is_array() || it->empty()) {
    throw ApiError(400, "bad_request",
                   "measurements must be a non-empty array of {rpm, aor_deg, aor_sd_deg}",
                   "measurements");
  }
  if (it->size() > kMaxBatchPoints) {
    throw ApiError(422, "out_of_range",
                   "at most " + std::to_string(kMaxBatchPoints) + " measurements", "measurements");
  }
  // A model with covariate terms reads them at every measurement, as a prediction does.
  const auto covariates = covariate_names(active->model);
  std::set<std::string> allowed(covariates.begin(), covariates.end());
  for (const ParamDoc* f : {&rpm_param(), &aor_param(), &sd_field()}) allowed.insert(f->name);
  std::vector<model::Observation> measured;
  for (std::size_t i = 0; i < it->size(); ++i) {
    const auto& m = (*it)[i];
    const std::string where = "measurements[" + std::to_string(i) + "].";
    if (!m.is_object()) {
      throw ApiError(400, "bad_request", where + " must be an object", "measurements");
    }
    check_keys(m, allowed, where);
    model::Observation o = query_point(0, 0, json_double(m, rpm_param(), where), d);
    o.aor_deg = json_double(m, aor_param(), where);
    o.sd_deg =
        json_optional_double(m, sd_field(), where).value_or(sd_field().fallback.get<double>());
    const ParamDoc& range = covariates_param();
    for (const auto& name : covariates) {
      o.covariates[name] = json_double(m, name, *range.min, *range.max, where);
    }
    measured.push_back(o);
  }
  const auto c = model::calibrate(active->model, measured, options);
  nlohmann::json locus = nlohmann::json::array();
  for (const auto& p : c.locus) locus.push_back(locus_point_json(p));
  nlohmann::json out = {{"model_version", active->version},
                        {"preset", preset},
                        {"n", c.n},
                        {"chi2_min", c.chi2_min},
                        {"dof", c.dof},
                        {"separable", c.separable},
                        {"friction_factor", c.friction_factor},
                        {"friction_factor_se", c.friction_factor_se},
                        {"found", c.found},
                        {"prior_on_locus", c.prior_on_locus},
                        {"identifiability", c.identifiability},
                        {"locus", locus}};
  out["chosen"] = c.found ? locus_point_json(c.chosen) : nlohmann::json(nullptr);
  return json_response(200, out);
}

nlohmann::json active_model_json(const service::ActiveModel& m) {
  nlohmann::json j = model::model_to_json(m.model);
  j["version"] = m.version;
  j["preset"] = m.preset;
  j["fitted_at"] = m.fitted_at.empty() ? nlohmann::json(nullptr) : nlohmann::json(m.fitted_at);
  return j;
}

Response get_model(ServiceContext& ctx, const Request& request) {
  check_query_params(request, model_query());
  const auto [active, preset] = query_model(ctx, request);
  nlohmann::json j = active_model_json(*active);
  j["requested_preset"] = preset;
  return json_response(200, j);
}

Response get_model_versions(ServiceContext& ctx, const Request& request) {
  check_query_params(request, {versions_preset_param()});
  const std::string preset = param_string(request, versions_preset_param()).value_or("");
  nlohmann::json versions = nlohmann::json::array();
  const auto reference = ctx.models.reference();
  versions.push_back({{"version", 0},
                      {"preset", nullptr},
                      {"form", reference->model.form.name},
                      {"model", reference->model.name},
                      {"n", nullptr},
                      {"chi2_dof", nullptr},
                      {"fitted_at", nullptr}});
  for (const auto& v : ctx.store.model_versions().list(preset)) {
    nlohmann::json chi2 = std::isfinite(v.chi2_dof) ? nlohmann::json(v.chi2_dof) : nullptr;
    versions.push_back(
        {{"version", v.id},
         {"preset", v.preset},
         {"form", v.form},
         {"coefficients", nlohmann::json::parse(v.coefficients_json, nullptr, false)},
         {"n", v.n},
         {"chi2_dof", chi2},
         {"result_ids", v.result_ids},
         {"fitted_at", v.fitted_at}});
  }
  return json_response(200, {{"versions", versions}});
}

// --- request body schemas, from the fields above -----------------------------------------------

nlohmann::json predict_body_schema() {
  using namespace schema;
  Json point = fields_schema({mu_s_param(), mu_r_param(), rpm_param(), diameter_param()});
  point["additionalProperties"] =
      described(param_schema(covariates_param())["additionalProperties"],
                "a covariate the model's extra terms read");
  Json points = array(point, "the points to predict, answered in order");
  points["maxItems"] = kMaxBatchPoints;
  Json s = fields_schema({preset_param(), version_param()});
  s["properties"]["points"] = points;
  s["required"] = {"points"};
  return s;
}

nlohmann::json calibrate_body_schema() {
  using namespace schema;
  Json measurement = fields_schema({rpm_param(), aor_param(), sd_field()});
  measurement["additionalProperties"] =
      described(param_schema(covariates_param())["additionalProperties"],
                "a covariate the model's extra terms read, required when it has such terms");
  Json measurements =
      array(measurement, "AoR measured at drum speeds, in the drum of drum_diameter_m");
  measurements["minItems"] = 1;
  measurements["maxItems"] = kMaxBatchPoints;
  Json s =
      fields_schema({preset_param(), version_param(), calibrate_diameter_field(), prior_field()});
  s["properties"]["measurements"] = measurements;
  s["required"] = {"measurements"};
  return s;
}

}  // namespace

void add_model_routes(Router& router, ServiceContext& ctx) {
  ServiceContext* c = &ctx;
  const std::string pinning =
      "model_version pins the answer to one stored version (0: the paper model), so a search "
      "sees one model while refits land; without it the preset's current model answers.";
  router.add({"GET",
              "/v1/model",
              [c](const Request& r) { return get_model(*c, r); },
              {"The model answering predictions: version, form, coefficients, stderr, chi2_dof, "
               "n, domain, fitted_at",
               model_query(),
               "",
               {200, 404, 422},
               {json_content(schema::ref("Model"))}}});
  router.add({"GET",
              "/v1/model/versions",
              [c](const Request& r) { return get_model_versions(*c, r); },
              {"Every model version: 0 (the built-in paper model) and each stored fit",
               {versions_preset_param()},
               "",
               {200, 422},
               {json_content(schema::ref("ModelVersions"))}}});
  router.add({"GET",
              "/v1/predict",
              [c](const Request& r) { return get_predict(*c, r); },
              {"Predicted dynamic AoR with its 95 % intervals (mean and new observation)",
               predict_query(),
               pinning + " At or above the critical speed (Fr >= 1) the answer is 422 "
                         "not_physical.",
               {200, 404, 422},
               {json_content(schema::ref("Prediction"))}}});
  router.add({"POST",
              "/v1/predict",
              [c](const Request& r) { return post_predict(*c, r); },
              {"Batch prediction, answered in order by one model version",
               {},
               pinning + " At most " + std::to_string(kMaxBatchPoints) + " points.",
               {200, 404, 422},
               {json_content(schema::ref("BatchPrediction"))},
               {json_content(predict_body_schema())}}});
  router.add({"GET",
              "/v1/predict/rpm",
              [c](const Request& r) { return get_predict_rpm(*c, r); },
              {"Drum speed giving a target AoR at given frictions",
               predict_rpm_query(),
               pinning + " Searches the model's fitted Froude domain unless extrapolate=true; "
                         "an unreachable target answers 200 with reachable false.",
               {200, 404, 422},
               {json_content(schema::ref("SpeedSolution"))}}});
  router.add({"POST",
              "/v1/calibrate",
              [c](const Request& r) { return post_calibrate(*c, r); },
              {"Friction locus and chosen (mu_s, mu_r) from AoR measured at several speeds",
               {},
               pinning,
               {200, 404, 422},
               {json_content(schema::ref("Calibration"))},
               {json_content(calibrate_body_schema())}}});
}

}  // namespace repose::api
