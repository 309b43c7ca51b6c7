#include "api/model_routes.hpp"

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>

#include "api/error.hpp"
#include "api/json_response.hpp"
#include "api/prediction_limits.hpp"
#include "api/query.hpp"
#include "engine/drum_spec.hpp"
#include "model/invert.hpp"
#include "model/model_json.hpp"
#include "model/predict.hpp"

namespace repose::api {
namespace {

// Query and field ranges at the API edge (shared with `repose predict`).
constexpr double kMuMax = kPredictMuMax;
constexpr double kRpmMin = kPredictRpmMin, kRpmMax = kPredictRpmMax;
constexpr double kDiameterMin = kPredictDiameterMinM, kDiameterMax = kPredictDiameterMaxM;
constexpr double kAorMax = kPredictAorMaxDeg;
constexpr double kCovariateLimit = 1e12;  // covariates: any finite value of sane magnitude

std::string preset_of(const std::string& value, const std::string& field) {
  for (const auto& name : engine::preset_names()) {
    if (name == value) return value;
  }
  throw ApiError(422, "out_of_range", field + " must be one of paper, quick, tiny", field);
}

// The model a request is answered with: a pinned version (model_version, 0 = the paper model),
// else the preset's current one. A pinned fit belongs to one preset; naming another is a 422.
struct Answering {
  std::shared_ptr<const ActiveModel> active;
  std::string preset;
};

Answering answering(ServiceContext& ctx, std::optional<std::string> preset,
                    std::optional<std::int64_t> version) {
  if (!version) {
    const std::string p = preset.value_or("paper");
    return {ctx.models.get(p), p};
  }
  auto active = ctx.models.version(*version, ctx.store);
  if (!active) {
    throw ApiError(404, "not_found",
                   "no model version " + std::to_string(*version) + " (see /v1/model/versions)",
                   "model_version");
  }
  if (*version == 0) return {active, preset.value_or("paper")};
  if (preset && *preset != active->preset) {
    throw ApiError(422, "out_of_range",
                   "model_version " + std::to_string(*version) + " is a fit of preset " +
                       active->preset + ", not " + *preset,
                   "model_version");
  }
  return {active, active->preset};
}

Answering query_model(ServiceContext& ctx, const Request& request) {
  std::optional<std::string> preset;
  if (auto it = request.query.find("preset"); it != request.query.end()) {
    preset = preset_of(it->second, "preset");
  }
  std::optional<std::int64_t> version;
  if (request.query.count("model_version")) {
    version = query_int(request, "model_version", 0, 0, INT64_MAX);
  }
  return answering(ctx, preset, version);
}

Answering body_model(ServiceContext& ctx, const nlohmann::json& body) {
  std::optional<std::string> preset;
  if (auto it = body.find("preset"); it != body.end()) {
    if (!it->is_string()) throw ApiError(400, "bad_request", "preset must be a string", "preset");
    preset = preset_of(it->get<std::string>(), "preset");
  }
  return answering(ctx, preset, json_optional_int(body, "model_version", 0, INT64_MAX));
}

double preset_diameter(const std::string& preset) {
  engine::DrumSpec spec;
  engine::preset_spec(preset, &spec);
  return spec.drum_diameter_m;
}

model::Observation query_point(double mu_s, double mu_r, double rpm, double diameter_m) {
  model::Observation o;
  o.mu_s = mu_s;
  o.mu_r = mu_r;
  o.drum_diameter_m = diameter_m;
  o.froude = model::froude_from_rpm(rpm, diameter_m);
  return o;
}

// The covariates the model's extra terms read (e.g. humidity_pct), beyond the built-in variables:
// each is a further query parameter (or point field) of that name.
std::vector<std::string> covariate_names(const model::Model& m) {
  std::vector<std::string> names;
  for (const auto& v : model::extra_variables(m.form)) {
    if (!model::is_builtin_variable(v)) names.push_back(v);
  }
  return names;
}

std::set<std::string> with_covariates(std::set<std::string> base,
                                      const std::vector<std::string>& covariates) {
  base.insert(covariates.begin(), covariates.end());
  return base;
}

void read_query_covariates(const Request& request, const std::vector<std::string>& names,
                           model::Observation* o) {
  for (const auto& name : names) {
    o->covariates[name] = query_double(request, name, -kCovariateLimit, kCovariateLimit);
  }
}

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
  check_query_names(
      request, with_covariates({"mu_s", "mu_r", "rpm", "diameter_m", "preset", "model_version"},
                               covariates));
  const double mu_s = query_double(request, "mu_s", 0.0, kMuMax);
  const double mu_r = query_double(request, "mu_r", 0.0, kMuMax);
  const double rpm = query_double(request, "rpm", kRpmMin, kRpmMax);
  const double d = query_optional_double(request, "diameter_m", kDiameterMin, kDiameterMax)
                       .value_or(preset_diameter(preset));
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
  check_keys(body, {"preset", "model_version", "points"});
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
  const auto allowed = with_covariates({"mu_s", "mu_r", "rpm", "diameter_m"}, covariates);
  std::vector<model::Observation> queries;
  for (std::size_t i = 0; i < it->size(); ++i) {
    const auto& p = (*it)[i];
    const std::string where = "points[" + std::to_string(i) + "].";
    if (!p.is_object()) throw ApiError(400, "bad_request", where + " must be an object", "points");
    check_keys(p, allowed, where);
    queries.push_back(query_point(
        json_double(p, "mu_s", 0, kMuMax, where), json_double(p, "mu_r", 0, kMuMax, where),
        json_double(p, "rpm", kRpmMin, kRpmMax, where),
        json_optional_double(p, "diameter_m", kDiameterMin, kDiameterMax, where)
            .value_or(default_d)));
    for (const auto& name : covariates) {
      queries.back().covariates[name] =
          json_double(p, name, -kCovariateLimit, kCovariateLimit, where);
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
  check_query_names(request, with_covariates({"mu_s", "mu_r", "aor_deg", "diameter_m", "preset",
                                              "extrapolate", "model_version"},
                                             covariates));
  const double mu_s = query_double(request, "mu_s", 0.0, kMuMax);
  const double mu_r = query_double(request, "mu_r", 0.0, kMuMax);
  const double aor = query_double(request, "aor_deg", 0.0, kAorMax);
  const double d = query_optional_double(request, "diameter_m", kDiameterMin, kDiameterMax)
                       .value_or(preset_diameter(preset));
  bool extrapolate = false;
  if (auto it = request.query.find("extrapolate"); it != request.query.end()) {
    if (it->second != "true" && it->second != "false") {
      throw ApiError(400, "bad_request", "extrapolate must be true or false", "extrapolate");
    }
    extrapolate = it->second == "true";
  }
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
  check_keys(body, {"preset", "model_version", "measurements", "drum_diameter_m", "prior_mu_s"});
  const auto [active, preset] = body_model(ctx, body);
  const double d = json_optional_double(body, "drum_diameter_m", kDiameterMin, kDiameterMax)
                       .value_or(preset_diameter(preset));
  model::CalibrateOptions options;
  options.prior_mu_s = json_optional_double(body, "prior_mu_s", 0.05, 1.0).value_or(0.8);
  auto it = body.find("measurements");
  if (it == body.end() || !it->is_array() || it->empty()) {
    throw ApiError(400, "bad_request",
                   "measurements must be a non-empty array of {rpm, aor_deg, aor_sd_deg}",
                   "measurements");
  }
  if (it->size() > kMaxBatchPoints) {
    throw ApiError(422, "out_of_range", "at most 10000 measurements", "measurements");
  }
  std::vector<model::Observation> measured;
  for (std::size_t i = 0; i < it->size(); ++i) {
    const auto& m = (*it)[i];
    const std::string where = "measurements[" + std::to_string(i) + "].";
    if (!m.is_object()) {
      throw ApiError(400, "bad_request", where + " must be an object", "measurements");
    }
    check_keys(m, {"rpm", "aor_deg", "aor_sd_deg"}, where);
    model::Observation o = query_point(0, 0, json_double(m, "rpm", kRpmMin, kRpmMax, where), d);
    o.aor_deg = json_double(m, "aor_deg", 0, kAorMax, where);
    o.sd_deg = json_optional_double(m, "aor_sd_deg", 1e-3, 45, where).value_or(0.5);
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

nlohmann::json active_model_json(const ActiveModel& m) {
  nlohmann::json j = model::model_to_json(m.model);
  j["version"] = m.version;
  j["preset"] = m.preset;
  j["fitted_at"] = m.fitted_at.empty() ? nlohmann::json(nullptr) : nlohmann::json(m.fitted_at);
  return j;
}

Response get_model(ServiceContext& ctx, const Request& request) {
  check_query_names(request, {"preset", "model_version"});
  const auto [active, preset] = query_model(ctx, request);
  nlohmann::json j = active_model_json(*active);
  j["requested_preset"] = preset;
  return json_response(200, j);
}

Response get_model_versions(ServiceContext& ctx, const Request& request) {
  check_query_names(request, {"preset"});
  std::string preset;
  if (auto it = request.query.find("preset"); it != request.query.end()) {
    preset = preset_of(it->second, "preset");
  }
  nlohmann::json versions = nlohmann::json::array();
  const auto reference = ctx.models.reference();
  versions.push_back({{"version", 0},
                      {"preset", nullptr},
                      {"form", reference->model.form.name},
                      {"model", reference->model.name},
                      {"n", nullptr},
                      {"chi2_dof", nullptr},
                      {"fitted_at", nullptr}});
  for (const auto& v : ctx.store.list_model_versions(preset)) {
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

}  // namespace

void add_model_routes(Router& router, ServiceContext& ctx) {
  ServiceContext* c = &ctx;
  const ParamDoc preset{"preset", "string", false,
                        "fidelity whose fitted model answers: paper (default), quick, tiny"};
  const ParamDoc version{"model_version", "integer", false,
                         "answer with this stored version (0: the paper model) instead of the "
                         "preset's current one; 404 when unknown"};
  router.add({"GET",
              "/v1/model",
              [c](const Request& r) { return get_model(*c, r); },
              {"The model answering predictions: version, form, coefficients, stderr, chi2_dof, "
               "n, domain, fitted_at",
               {preset, version},
               "",
               {200, 422}}});
  router.add(
      {"GET",
       "/v1/model/versions",
       [c](const Request& r) { return get_model_versions(*c, r); },
       {"Every stored model version (0 is the built-in paper model)", {preset}, "", {200, 422}}});
  router.add({"GET",
              "/v1/predict",
              [c](const Request& r) { return get_predict(*c, r); },
              {"Predicted dynamic AoR with its 95 % interval; a model with covariate terms (e.g. "
               "humidity_pct) needs one more number parameter per covariate, named as in /v1/model",
               {{"mu_s", "number", true, "sliding friction, 0..2"},
                {"mu_r", "number", true, "rolling friction, 0..2"},
                {"rpm", "number", true, "drum speed, 0.1..200"},
                {"diameter_m", "number", false, "drum diameter, default the preset's"},
                preset,
                version},
               "",
               {200, 400, 422}}});
  router.add({"POST",
              "/v1/predict",
              [c](const Request& r) { return post_predict(*c, r); },
              {"Batch prediction: {\"points\":[{\"mu_s\",\"mu_r\",\"rpm\"[,\"diameter_m\"]}]}",
               {},
               "application/json",
               {200, 400, 422}}});
  router.add({"GET",
              "/v1/predict/rpm",
              [c](const Request& r) { return get_predict_rpm(*c, r); },
              {"Drum speed giving a target AoR at given frictions",
               {{"mu_s", "number", true, "0..2"},
                {"mu_r", "number", true, "0..2"},
                {"aor_deg", "number", true, "target AoR, 0..90"},
                {"diameter_m", "number", false, "drum diameter"},
                {"extrapolate", "string", false, "true|false (default false)"},
                preset,
                version},
               "",
               {200, 400, 422}}});
  router.add({"POST",
              "/v1/calibrate",
              [c](const Request& r) { return post_calibrate(*c, r); },
              {"Friction locus and chosen point from AoR measured at speeds: "
               "{\"measurements\":[{\"rpm\",\"aor_deg\",\"aor_sd_deg\"}],\"prior_mu_s\"}",
               {},
               "application/json",
               {200, 400, 422}}});
}

}  // namespace repose::api
