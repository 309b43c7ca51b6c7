// GET /v1/predict, POST /v1/predict (a batch, answered point by point) and GET /v1/predict/rpm.
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>

#include "api/error.hpp"
#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/model_params.hpp"
#include "api/model_routes.hpp"
#include "api/predict_batch.hpp"
#include "api/predict_cache.hpp"
#include "api/prediction_text.hpp"
#include "api/query.hpp"
#include "api/service_error.hpp"
#include "model/invert.hpp"
#include "model/predict.hpp"
#include "service/predict.hpp"
#include "service/scale_up.hpp"

namespace repose::api {
namespace {

Response get_predict(service::App& app, const Request& request) {
  const auto [active, preset] = query_model(app, request);
  std::string key = normalized_query(request);
  if (std::optional<Response> cached = cached_prediction(key, active)) return std::move(*cached);
  const auto covariates = covariate_names(active->model);
  check_query_params(request, predict_query(), covariates);
  const double mu_s = param_double(request, mu_s_param());
  const double mu_r = param_double(request, mu_r_param());
  const double rpm = param_double(request, rpm_param());
  const double d =
      param_optional_double(request, diameter_param()).value_or(preset_diameter(preset));
  auto q = query_point(mu_s, mu_r, rpm, d);
  read_query_covariates(request, covariates, &q);
  const model::Prediction p = service::predict_point(active->model, q, "rpm");
  const auto scale = service::scale_up(service::scale_up_basis(active->model, active->preset), q,
                                       param_optional_double(request, particle_d50_param()));
  Response r;
  r.body = prediction_body(p, q, active->version, preset, scale);
  remember_prediction(std::move(key), active, r);
  return r;
}

// Ends of searched ranges to 9 significant digits: 5, not 4.999999999999999.
double rounded(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return std::strtod(text, nullptr);
}

Response get_predict_rpm(service::App& app, const Request& request) {
  const auto [active, preset] = query_model(app, request);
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

nlohmann::json predict_body_schema() {
  using namespace schema;
  Json point = fields_schema(
      {mu_s_param(), mu_r_param(), rpm_param(), diameter_param(), particle_d50_param()});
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

std::string ndjson_body_format() {
  return "one point per line, as a JSON object {mu_s, mu_r, rpm[, drum_diameter_m][, "
         "covariates]} (the JSON batch's points[i]); at most " +
         std::to_string(kMaxNdjsonPoints) + " lines";
}

std::string ndjson_answer_format() {
  return "one line per point, in order: the prediction (the JSON batch's predictions[i]) or "
         "{\"error\": {code, message, field}}; then {model_version, preset, n, n_failed}";
}

}  // namespace

void add_predict_routes(Router& router, service::App& app) {
  service::App* c = &app;
  const std::string pinning =
      "model_version pins the answer to one stored version (0: the paper model), so a search "
      "sees one model while refits land; without it the preset's current model answers. Numbers "
      "are the shortest decimals that read back exactly, in GET and POST alike.";
  router.add({"GET",
              "/v1/predict",
              [c](const Request& r) { return get_predict(*c, r); },
              {"Predicted dynamic AoR with its 95 % intervals (mean and new observation)",
               predict_query(),
               pinning + " At or above the critical speed (Fr >= 1) the answer is 422 "
                         "not_physical. outside_domain names the inputs outside the model's "
                         "fitted domain (GET /v1/model domain) when extrapolation is true.",
               {200, 404, 422},
               {json_content(schema::ref("Prediction"))}}});
  router.add(
      {"POST",
       "/v1/predict",
       [c](const Request& r) { return post_predict(*c, r); },
       {"Batch prediction, answered point by point, in order, by one model version",
        {preset_param(), version_param()},
        pinning + " At most " + std::to_string(kMaxBatchPoints) +
            " points. A point whose values cannot be predicted (a value missing, not a number "
            "or out of range: 400 bad_request or 422 out_of_range; Fr >= 1: 422 not_physical) "
            "answers {\"error\": {code, message, field}} in its place, field naming it as "
            "points[i].x, and the others their predictions: the answer is 200 with n_failed "
            "counting them. A request malformed as a whole (not an object, points not an array "
            "or too long, a point not an object or with an unknown key, an unknown preset or "
            "version) is refused whole with its 400, 404 or 422. Larger batches come as " +
            kNdjsonMediaType + ": one point object per line (blank lines skipped), at most " +
            std::to_string(kMaxNdjsonPoints) + " points and " +
            std::to_string(kMaxNdjsonBodyBytes) +
            " bytes, preset and model_version in the query (a JSON body may name them in the query "
            "too; its own win); "
            "the answer is NDJSON too: line i is what predictions[i] of the JSON answer would "
            "be, and a last line {model_version, preset, n, n_failed}. A line that is not a "
            "JSON object refuses the batch (400 bad_json, field points[i]).",
        {200, 404, 422},
        {json_content(schema::ref("BatchPrediction")),
         {kNdjsonMediaType, schema::string(ndjson_answer_format())}},
        {json_content(predict_body_schema()),
         {kNdjsonMediaType, schema::string(ndjson_body_format()), kMaxNdjsonBodyBytes}}}});
  router.add({"GET",
              "/v1/predict/rpm",
              [c](const Request& r) { return get_predict_rpm(*c, r); },
              {"Drum speed giving a target AoR at given frictions",
               predict_rpm_query(),
               pinning + " Searches the model's fitted Froude domain unless extrapolate=true; "
                         "an unreachable target answers 200 with reachable false.",
               {200, 404, 422},
               {json_content(schema::ref("SpeedSolution"))}}});
}

}  // namespace repose::api
