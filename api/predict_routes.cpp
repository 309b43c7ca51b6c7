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
#include "api/prediction_text.hpp"
#include "api/query.hpp"
#include "api/service_error.hpp"
#include "service/predict.hpp"
#include "service/scale_up.hpp"
#include "model/invert.hpp"
#include "model/predict.hpp"

namespace repose::api {
namespace {

Response get_predict(service::App& app, const Request& request) {
  const auto [active, preset] = query_model(app, request);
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
  const auto scale =
      service::scale_up(service::scale_up_basis(active->model, active->preset), q,
                        param_optional_double(request, particle_d50_param()));
  Response r;
  r.body = prediction_body(p, q, active->version, preset, scale);
  return r;
}

// One point of a batch: the query, or why it cannot be predicted.
struct BatchPoint {
  model::Observation query;
  std::optional<double> particle_d50_m;
  std::optional<ApiError> error;
};

// Reads points[i]. The shape of the batch (an object with only known keys) is the request's:
// a point that breaks it fails the whole request. Its values are the point's own: a missing,
// non-numeric or out-of-range value fails that point alone.
BatchPoint batch_point(const nlohmann::json& p, std::size_t i, const std::set<std::string>& allowed,
                       const std::vector<std::string>& covariates, double default_d) {
  const std::string where = "points[" + std::to_string(i) + "].";
  if (!p.is_object()) {
    throw ApiError(400, "bad_request", "points[" + std::to_string(i) + "] must be an object",
                   "points[" + std::to_string(i) + "]");
  }
  check_keys(p, allowed, where);
  BatchPoint out;
  try {
    out.query = query_point(json_double(p, mu_s_param(), where),
                            json_double(p, mu_r_param(), where), json_double(p, rpm_param(), where),
                            json_optional_double(p, diameter_param(), where).value_or(default_d));
    out.particle_d50_m = json_optional_double(p, particle_d50_param(), where);
    const ParamDoc& range = covariates_param();
    for (const auto& name : covariates) {
      out.query.covariates[name] = json_double(p, name, *range.min, *range.max, where);
    }
  } catch (const ApiError& e) {
    out.error = e;
  }
  return out;
}

void append_error(std::string* out, const ApiError& e) {
  nlohmann::json error = {{"code", e.code()}, {"message", e.message()}};
  error["field"] = e.field().empty() ? nlohmann::json(nullptr) : nlohmann::json(e.field());
  out->append(json_text(nlohmann::json{{"error", error}}));
}

Response post_predict(service::App& app, const Request& request) {
  const nlohmann::json body = parse_json_object(request.body);
  check_keys(body, {preset_param().name, version_param().name, "points"});
  const auto [active, preset] = body_model(app, body);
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
  for (const ParamDoc* f :
       {&mu_s_param(), &mu_r_param(), &rpm_param(), &diameter_param(), &particle_d50_param()})
    allowed.insert(f->name);
  std::vector<BatchPoint> points;
  points.reserve(it->size());
  for (std::size_t i = 0; i < it->size(); ++i)
    points.push_back(batch_point((*it)[i], i, allowed, covariates, default_d));

  const service::ScaleUpBasis basis = service::scale_up_basis(active->model, active->preset);
  std::string predictions;
  predictions.reserve(points.size() * 300);
  std::size_t failed = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i) predictions.push_back(',');
    BatchPoint& b = points[i];
    if (!b.error) {
      const std::string field = "points[" + std::to_string(i) + "].rpm";
      try {
        const model::Prediction p =
            service::predict_point(active->model, b.query, field, field + ": ");
        predictions.push_back('{');
        append_prediction_keys(&predictions, p, b.query,
                               service::scale_up(basis, b.query, b.particle_d50_m));
        predictions.push_back('}');
        continue;
      } catch (const service::Error& e) {
        b.error = api_error(e);
      }
    }
    ++failed;
    append_error(&predictions, *b.error);
  }
  Response r;
  r.body = "{\"model_version\":" + std::to_string(active->version) + ",\"preset\":\"" + preset +
           "\",\"n\":" + std::to_string(points.size()) + ",\"n_failed\":" + std::to_string(failed) +
           ",\"predictions\":[" + predictions + "]}";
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
  Json point = fields_schema({mu_s_param(), mu_r_param(), rpm_param(), diameter_param(),
                              particle_d50_param()});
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
        {},
        pinning + " At most " + std::to_string(kMaxBatchPoints) +
            " points. A point whose values cannot be predicted (a value missing, not a number "
            "or out of range: 400 bad_request or 422 out_of_range; Fr >= 1: 422 not_physical) "
            "answers {\"error\": {code, message, field}} in its place, field naming it as "
            "points[i].x, and the others their predictions: the answer is 200 with n_failed "
            "counting them. A request malformed as a whole (not an object, points not an array "
            "or too long, a point not an object or with an unknown key, an unknown preset or "
            "version) is refused whole with its 400, 404 or 422.",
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
}

}  // namespace repose::api
