#include "api/predict_batch.hpp"

#include <cctype>
#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "api/batch_points.hpp"
#include "api/error.hpp"
#include "api/json_body.hpp"
#include "api/json_response.hpp"
#include "api/model_params.hpp"
#include "api/model_routes.hpp"
#include "api/prediction_text.hpp"
#include "api/query.hpp"
#include "api/service_error.hpp"
#include "model/predict.hpp"
#include "service/predict.hpp"
#include "service/scale_up.hpp"

namespace repose::api {
namespace {

// One point of a batch: the query, or why it cannot be predicted.
struct BatchPoint {
  model::Observation query;
  std::optional<double> particle_d50_m;  // what scale_up compares the drum with, when given
  std::optional<ApiError> error;
};

// What every point of one batch is read against.
struct BatchModel {
  const model::Model* model;
  std::vector<std::string> covariates;
  std::set<std::string> allowed;  // a point's keys
  double default_d;
  service::ScaleUpBasis basis;  // the drums and particles of the model's runs
};

BatchModel batch_model(const service::ActiveModel& active, const std::string& preset) {
  BatchModel out{&active.model,
                 covariate_names(active.model),
                 {},
                 preset_diameter(preset),
                 service::scale_up_basis(active.model, active.preset)};
  out.allowed.insert(out.covariates.begin(), out.covariates.end());
  for (const ParamDoc* f :
       {&mu_s_param(), &mu_r_param(), &rpm_param(), &diameter_param(), &particle_d50_param()})
    out.allowed.insert(f->name);
  return out;
}

// Reads points[i]. The shape of the batch (an object with only known keys) is the request's:
// a point that breaks it fails the whole request. Its values are the point's own: a missing,
// non-numeric or out-of-range value fails that point alone.
BatchPoint batch_point(const nlohmann::json& p, std::size_t i, const BatchModel& b) {
  const std::string where = "points[" + std::to_string(i) + "].";
  if (!p.is_object()) {
    throw ApiError(400, "bad_request", "points[" + std::to_string(i) + "] must be an object",
                   "points[" + std::to_string(i) + "]");
  }
  check_keys(p, b.allowed, where);
  BatchPoint out;
  try {
    out.query = query_point(json_double(p, mu_s_param(), where),
                            json_double(p, mu_r_param(), where), json_double(p, rpm_param(), where),
                            json_optional_double(p, diameter_param(), where).value_or(b.default_d));
    out.particle_d50_m = json_optional_double(p, particle_d50_param(), where);
    const ParamDoc& range = covariates_param();
    for (const auto& name : b.covariates) {
      out.query.covariates[name] = json_double(p, name, *range.min, *range.max, where);
    }
  } catch (const ApiError& e) {
    out.error = e;
  }
  return out;
}

// json_number's range check (api/query.cpp), without building the field's name.
bool in_range(double v, const ParamDoc& p) {
  const double lo = p.min.value_or(-HUGE_VAL), hi = p.max.value_or(HUGE_VAL);
  return std::isfinite(v) && (p.min_open ? v > lo : v >= lo) && (p.max_open ? v < hi : v <= hi);
}

// A scanned point: read here when every value is present and in range (the common case), else
// as the object nlohmann::json would have read, by batch_point, for the very same error.
BatchPoint raw_point(const RawPoint& r, std::size_t i, const BatchModel& b) {
  if (b.covariates.empty() && r.mu_s && r.mu_r && r.rpm && in_range(*r.mu_s, mu_s_param()) &&
      in_range(*r.mu_r, mu_r_param()) && in_range(*r.rpm, rpm_param()) &&
      (!r.drum_diameter_m || in_range(*r.drum_diameter_m, diameter_param()))) {
    return {query_point(*r.mu_s, *r.mu_r, *r.rpm, r.drum_diameter_m.value_or(b.default_d)), {}, {}};
  }
  nlohmann::json p = nlohmann::json::object();
  if (r.mu_s) p["mu_s"] = *r.mu_s;
  if (r.mu_r) p["mu_r"] = *r.mu_r;
  if (r.rpm) p["rpm"] = *r.rpm;
  if (r.drum_diameter_m) p["drum_diameter_m"] = *r.drum_diameter_m;
  return batch_point(p, i, b);
}

void append_error(std::string* out, const ApiError& e) {
  nlohmann::json error = {{"code", e.code()}, {"message", e.message()}};
  error["field"] = e.field().empty() ? nlohmann::json(nullptr) : nlohmann::json(e.field());
  out->append(json_text(nlohmann::json{{"error", error}}));
}

// Appends points[i]'s answer: its prediction's keys in braces, or its error. False: an error.
bool append_point(std::string* out, BatchPoint& point, std::size_t i, const BatchModel& b) {
  if (!point.error) {
    model::Prediction p = model::predict(*b.model, point.query);
    const std::string why = model::physical_check(&p, point.query.froude);
    if (why.empty()) {
      out->push_back('{');
      append_prediction_keys(out, p, point.query,
                             service::scale_up(b.basis, point.query, point.particle_d50_m));
      out->push_back('}');
      return true;
    }
    // service::predict_point's error, its field's name built only now.
    const std::string field = "points[" + std::to_string(i) + "].rpm";
    point.error =
        api_error(service::Error(service::ErrorKind::kNotPhysical, field + ": " + why, field));
  }
  append_error(out, *point.error);
  return false;
}

std::string summary_keys(std::int64_t version, const std::string& preset, std::size_t n,
                         std::size_t failed) {
  return "\"model_version\":" + std::to_string(version) + ",\"preset\":\"" + preset +
         "\",\"n\":" + std::to_string(n) + ",\"n_failed\":" + std::to_string(failed);
}

Response post_json(service::App& app, const Request& request) {
  // The query may name the model too (as for NDJSON); its errors name the parameter.
  std::optional<service::Answering> from_query;
  if (!request.query.empty()) {
    check_query_params(request, {preset_param(), version_param()});
    from_query = query_model(app, request);
  }
  std::optional<RawBatch> scanned = scan_json_batch(request.body, kMaxBatchPoints);
  nlohmann::json body;
  nlohmann::json model_fields = nlohmann::json::object();  // what body_model reads
  if (scanned) {
    if (scanned->preset) model_fields[preset_param().name] = *scanned->preset;
    if (scanned->model_version) model_fields[version_param().name] = *scanned->model_version;
  } else {
    body = parse_json_object(request.body);
    check_keys(body, {preset_param().name, version_param().name, "points"});
  }
  const bool body_names_model =
      scanned ? scanned->preset || scanned->model_version
              : body.contains(preset_param().name) || body.contains(version_param().name);
  // The body's own preset and model_version win over the query's.
  const auto [active, preset] = from_query && !body_names_model
                                    ? *from_query
                                    : body_model(app, scanned ? model_fields : body);
  const BatchModel b = batch_model(*active, preset);
  std::vector<BatchPoint> points;
  if (scanned) {
    points.reserve(scanned->points.size());
    for (std::size_t i = 0; i < scanned->points.size(); ++i)
      points.push_back(raw_point(scanned->points[i], i, b));
  } else {
    auto it = body.find("points");
    if (it == body.end() || !it->is_array()) {
      throw ApiError(400, "bad_request", "points must be an array of {mu_s, mu_r, rpm}", "points");
    }
    if (it->size() > kMaxBatchPoints) {
      throw ApiError(422, "out_of_range",
                     "points may hold at most " + std::to_string(kMaxBatchPoints) + " entries",
                     "points");
    }
    points.reserve(it->size());
    for (std::size_t i = 0; i < it->size(); ++i) points.push_back(batch_point((*it)[i], i, b));
  }
  const std::string head = "{" + summary_keys(active->version, preset, points.size(), 0);
  Response r;
  r.body.reserve(head.size() + 32 + points.size() * 320);
  r.body.append(head);
  const std::size_t failed_at = r.body.size() - 1;  // the "0" of n_failed, rewritten below
  r.body.append(",\"predictions\":[");
  std::size_t failed = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i) r.body.push_back(',');
    if (!append_point(&r.body, points[i], i, b)) ++failed;
  }
  r.body.append("]}");
  if (failed) r.body.replace(failed_at, 1, std::to_string(failed));
  return r;
}

// Answers each line as it is read: no list of points, the answer the only thing that grows.
Response post_ndjson(service::App& app, const Request& request) {
  check_query_params(request, {preset_param(), version_param()});
  const auto [active, preset] = query_model(app, request);
  const BatchModel b = batch_model(*active, preset);
  const std::string_view body = request.body;
  Response r;
  r.content_type = kNdjsonMediaType;
  r.body.reserve(body.size() * 8);  // an answer line is about 7 times its point's line
  std::size_t n = 0, failed = 0, start = 0;
  while (start < body.size()) {
    std::size_t stop = body.find('\n', start);
    if (stop == std::string_view::npos) stop = body.size();
    std::string_view line = body.substr(start, stop - start);
    start = stop + 1;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;  // a blank line
    if (n == kMaxNdjsonPoints) {
      throw ApiError(
          422, "out_of_range",
          "an NDJSON batch may hold at most " + std::to_string(kMaxNdjsonPoints) + " points",
          "points");
    }
    BatchPoint point;
    if (const std::optional<RawPoint> raw = scan_point(line)) {
      point = raw_point(*raw, n, b);
    } else {
      nlohmann::json p;
      try {
        p = parse_json_object(std::string(line));  // its NUL, depth and object checks
      } catch (const ApiError& e) {
        throw ApiError(400, "bad_json",
                       "line " + std::to_string(n + 1) + " of the NDJSON body: " + e.message(),
                       "points[" + std::to_string(n) + "]");
      }
      point = batch_point(p, n, b);
    }
    if (!append_point(&r.body, point, n, b)) ++failed;
    r.body.push_back('\n');
    ++n;
  }
  r.body.append("{").append(summary_keys(active->version, preset, n, failed)).append("}\n");
  return r;
}

bool is_ndjson(const std::string& content_type) {
  std::string type = content_type.substr(0, content_type.find(';'));
  for (char& c : type) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto first = type.find_first_not_of(" \t");
  if (first == std::string::npos) return false;
  type = type.substr(first, type.find_last_not_of(" \t") + 1 - first);
  return type == kNdjsonMediaType;
}

}  // namespace

Response post_predict(service::App& app, const Request& request) {
  return is_ndjson(request.content_type) ? post_ndjson(app, request) : post_json(app, request);
}

}  // namespace repose::api
