#include "api/openapi.hpp"

#include <cctype>
#include <map>
#include <set>
#include <stdexcept>

#include "service/diagnosis_limits.hpp"
#include "api/job_routes.hpp"
#include "api/model_routes.hpp"
#include "api/openapi_schemas.hpp"
#include "api/predict_batch.hpp"
#include "api/query.hpp"
#include "api/sweep_routes.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

const std::map<int, std::string>& status_texts() {
  static const std::map<int, std::string> kTexts = {
      {200, "OK"},
      {201, "Created"},
      {202, "Accepted"},
      {400, "Malformed request: bad JSON or CSV, a missing, unknown or mistyped field"},
      {401, "Unauthorized: this server needs a bearer token on mutating requests"},
      {403,
       "Refused as a web page's request: an Origin other than this server's own "
       "(cross_origin), or a Host that is not one of its loopback names (host_not_allowed)"},
      {404, "Not found"},
      {405, "Method not allowed"},
      {409, "Conflict"},
      {413, "Body too large"},
      {415, "A body in a media type the route does not document (unsupported_media_type)"},
      {422, "A value out of range, too costly, or not physical"},
      {503,
       "Not answered: the database is busy (busy), or the work was stopped before it finished "
       "because the server is stopping (cancelled); nothing was stored, retry"}};
  return kTexts;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool is_path_parameter(const std::string& segment) {
  return segment.size() > 2 && segment.front() == '{' && segment.back() == '}';
}

bool is_version_segment(const std::string& segment) {
  if (segment.size() < 2 || segment[0] != 'v') return false;
  for (std::size_t i = 1; i < segment.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(segment[i]))) return false;
  return true;
}

std::vector<std::string> segments_of(const std::string& pattern) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= pattern.size()) {
    std::size_t slash = pattern.find('/', start);
    if (slash == std::string::npos) slash = pattern.size();
    if (slash > start) out.push_back(pattern.substr(start, slash - start));
    start = slash + 1;
  }
  return out;
}

json error_content() {
  return {{"application/json", {{"schema", {{"$ref", "#/components/schemas/Error"}}}}}};
}

json error_response_doc(int status) {
  const auto it = status_texts().find(status);
  return {{"description", it == status_texts().end() ? "Error" : it->second},
          {"content", error_content()}};
}

json parameters_of(const Route& route) {
  json params = json::array();
  for (const std::string& segment : segments_of(route.pattern)) {
    if (!is_path_parameter(segment)) continue;
    const std::string name = segment.substr(1, segment.size() - 2);
    if (name == "id") {
      params.push_back({{"name", name},
                        {"in", "path"},
                        {"required", true},
                        {"description", "the resource's id (a positive integer; else 404)"},
                        {"schema", {{"type", "integer"}, {"minimum", 1}}}});
    } else {
      params.push_back({{"name", name},
                        {"in", "path"},
                        {"required", true},
                        {"description", "the resource's name (an unknown one is a 404)"},
                        {"schema", {{"type", "string"}, {"minLength", 1}}}});
    }
  }
  for (const ParamDoc& p : route.doc.query) {
    ParamDoc undescribed = p;
    undescribed.description.clear();
    json param = {{"name", p.name},
                  {"in", "query"},
                  {"required", p.required},
                  {"description", p.description},
                  {"schema", param_schema(undescribed)}};
    if (p.type == ParamType::kNumberMap) {
      param["style"] = "form";
      param["explode"] = true;
    }
    params.push_back(param);
  }
  for (const ParamDoc& p : route.doc.headers) {
    ParamDoc undescribed = p;
    undescribed.description.clear();
    params.push_back({{"name", p.name},
                      {"in", "header"},
                      {"required", p.required},
                      {"description", p.description},
                      {"schema", param_schema(undescribed)}});
  }
  return params;
}

json content_of(const std::vector<Content>& contents) {
  json content = json::object();
  for (const Content& c : contents) content[c.media_type] = {{"schema", c.schema}};
  return content;
}

json responses_of(const Route& route) {
  json responses = json::object();
  for (int status : route.doc.responses) {
    if (status >= 400) {
      responses[std::to_string(status)] = error_response_doc(status);
    } else {
      responses[std::to_string(status)] = {{"description", status_texts().at(status)},
                                           {"content", content_of(route.doc.produces)}};
    }
  }
  if (route.method == "GET" && responses.contains("200")) {
    responses["304"] = {
        {"description",
         "Not modified (no body): the request's If-None-Match names the ETag this answer "
         "would carry. Every 200 answer to a GET has an ETag and Cache-Control: no-cache."}};
  }
  std::set<int> implied;
  if (!route.doc.query.empty() || !route.doc.body.empty()) implied.insert(400);
  if (route.pattern.find('{') != std::string::npos) implied.insert(404);
  if (route.mutating) implied.insert(401);
  implied.insert(403);  // the Host check covers reads too; the Origin check, mutating routes
  if (!route.doc.body.empty()) {
    implied.insert(413);
    implied.insert(415);
  }
  for (int status : implied) {
    if (!responses.contains(std::to_string(status)))
      responses[std::to_string(status)] = error_response_doc(status);
  }
  responses["default"] = {
      {"description",
       "Any other error in the same format: 405 method_not_allowed, 500 internal (with a "
       "reference to the server log), 503 busy and 507 storage_full (nothing stored; retry)"},
      {"content", error_content()}};
  return responses;
}

std::string limits_text() {
  return "Limits: a request body of at most " + std::to_string(kDocumentedMaxBodyBytes) +
         " bytes (413 beyond), headers of at most 16 KiB, JSON nesting of at most " +
         std::to_string(kMaxJsonDepth) + " levels (400), at most " +
         std::to_string(kMaxBatchPoints) + " points per batch prediction or calibration (" +
         std::to_string(kMaxNdjsonPoints) + " and " + std::to_string(kMaxNdjsonBodyBytes) +
         " bytes for an NDJSON batch prediction), " +
         std::to_string(kMaxSweepJobs) + " jobs per sweep, " + std::to_string(kMaxPageSize) +
         " jobs per page, and a diagnosis of at most " + std::to_string(service::kMaxDiagnosisTests) +
         " candidate tests and " + std::to_string(service::kMaxDiagnosisRowFits) +
         " row-fits (rows x (tests + rows); 422 too_costly beyond). Paths, query parameters and "
         "CSV bodies must be valid UTF-8.";
}

json info_of(const std::string& version) {
  return {{"title", "Repose"},
          {"version", version},
          {"description",
           "Rotating-drum DEM jobs, a fitted dynamic angle-of-repose model and its predictions. "
           "Errors are always {\"error\":{\"code\",\"message\",\"field\"}}. " +
               limits_text()},
          {"x-limits",
           {{"max_body_bytes", kDocumentedMaxBodyBytes},
            {"max_json_depth", kMaxJsonDepth},
            {"max_batch_points", kMaxBatchPoints},
            {"max_ndjson_batch_points", kMaxNdjsonPoints},
            {"max_ndjson_body_bytes", kMaxNdjsonBodyBytes},
            {"max_sweep_jobs", kMaxSweepJobs},
            {"max_page_size", kMaxPageSize},
            {"max_diagnosis_tests", service::kMaxDiagnosisTests},
            {"max_diagnosis_row_fits", service::kMaxDiagnosisRowFits}}}};
}

}  // namespace

std::string operation_id(const std::string& method, const std::string& pattern) {
  std::string id = lower(method);
  const auto segments = segments_of(pattern);
  bool any = false;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    std::string word = segments[i];
    if (is_path_parameter(word) || (i == 0 && is_version_segment(word))) continue;
    const bool before_parameter = i + 1 < segments.size() && is_path_parameter(segments[i + 1]);
    if (before_parameter && word.size() > 1 && word.back() == 's') word.pop_back();
    bool start = true;
    for (char c : word) {
      if (!std::isalnum(static_cast<unsigned char>(c))) {
        start = true;
        continue;
      }
      id += start ? static_cast<char>(std::toupper(static_cast<unsigned char>(c)))
                  : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      start = false;
    }
    any = true;
  }
  return any ? id : id + "Root";
}

json openapi_document(const Router& router, const std::string& version) {
  json paths = json::object();
  std::set<std::string> ids;
  for (const Route& route : router.routes()) {
    const std::string id = operation_id(route.method, route.pattern);
    if (!ids.insert(id).second) throw std::logic_error("duplicate operationId " + id);
    json op = {{"summary", route.doc.summary}, {"operationId", id}};
    if (!route.doc.description.empty()) op["description"] = route.doc.description;
    if (json params = parameters_of(route); !params.empty()) op["parameters"] = params;
    if (!route.doc.body.empty()) {
      op["requestBody"] = {{"required", true},
                           {"description", "At most " + std::to_string(kDocumentedMaxBodyBytes) +
                                               " bytes; JSON nesting at most " +
                                               std::to_string(kMaxJsonDepth) + " levels"},
                           {"content", content_of(route.doc.body)}};
    }
    op["responses"] = responses_of(route);
    if (route.mutating) {
      // A bearer token, or none when the server runs without --token-file.
      json requirement = json::object();
      requirement["bearer"] = json::array();
      op["security"] = json::array({requirement, json::object()});
    }
    paths[route.pattern][lower(route.method)] = op;
  }
  return {
      {"openapi", "3.1.0"},
      {"info", info_of(version)},
      {"servers",
       {{{"url", "http://127.0.0.1:8080"},
         {"description",
          "the default of `repose serve` (loopback, port 8080); --host and --port change "
          "it, and a client may point at any address the server was started on"}}}},
      {"paths", paths},
      {"components",
       {{"securitySchemes",
         {{"bearer",
           {{"type", "http"},
            {"scheme", "bearer"},
            {"description", "needed on POST and DELETE when the server runs with --token-file"}}}}},
        {"schemas", component_schemas()}}}};
}

}  // namespace repose::api
