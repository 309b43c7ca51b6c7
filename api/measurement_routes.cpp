#include "api/measurement_routes.hpp"
#include "api/error.hpp"
#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/query.hpp"
#include "api/stored_dataset.hpp"
#include "model/measurements_csv.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

const ParamDoc& csv_name_param() {
  static const ParamDoc p{.name = "name",
                          .description =
                              "the dataset's name (CSV bodies; a JSON body names it "
                              "in its own name field)",
                          .pattern = kLabelPattern};
  return p;
}
const ParamDoc& name_field() {
  static const ParamDoc p{.name = "name",
                          .required = true,
                          .description = "the dataset's name",
                          .pattern = kLabelPattern};
  return p;
}
const ParamDoc& replace_param() {
  static const ParamDoc p{.name = "replace",
                          .type = ParamType::kBoolean,
                          .description =
                              "store the dataset in place of one of the same name (200) instead "
                              "of refusing it (409); refused still (409) when a stored model "
                              "extension was found on that dataset",
                          .fallback = false};
  return p;
}
bool is_csv(const Request& r) {
  return r.content_type.rfind("text/csv", 0) == 0;
}

// The body as a JSON object; a body that is not one is answered with the media types this route
// takes, since a CSV sent without Content-Type: text/csv is read as JSON.
json parse_json_body(const std::string& body) {
  try {
    return parse_json_object(body);
  } catch (const ApiError& e) {
    if (e.code() != "bad_json") throw;
    throw ApiError(400, "bad_json",
                   e.message() +
                       ": POST /v1/measurements takes application/json ({\"name\", \"rows\"}) or "
                       "text/csv; a CSV dataset needs the header Content-Type: text/csv (and "
                       "?name=)",
                   "Content-Type");
  }
}

Response post_measurements(service::App& app, const Request& req) {
  std::string name, format, body = req.body;
  const bool replace = param_bool(req, replace_param());
  if (is_csv(req)) {
    check_query_params(req, {csv_name_param(), replace_param()});
    const auto value = param_string(req, csv_name_param());
    if (!value || value->empty())
      throw ApiError(400, "bad_request", "a CSV dataset needs ?name=", "name");
    name = checked_label(*value, "name");
    format = "csv";
  } else {
    const json j = parse_json_body(req.body);
    check_keys(j, {name_field().name, "rows", default_mu_s_field().name, default_mu_r_field().name,
                   default_diameter_field().name});
    if (!j.contains("name") || !j.at("name").is_string() || j.at("name").get<std::string>().empty())
      throw ApiError(400, "bad_request", "name must be a non-empty string", "name");
    name = checked_label(j.at("name").get<std::string>(), "name");
    format = "json";
  }
  // Everything is checked before anything is stored.
  const model::MeasurementSet set = parse_dataset(format, body);
  json labels = json::array();
  for (const auto& [label, values] : set.labels) labels.push_back(label);
  const json columns = {{"covariates", set.covariates}, {"labels", labels}};
  service::DatasetRecord rec{
      0, name, format, body, static_cast<std::int64_t>(set.size()), columns.dump(), ""};
  const service::StoredRecord stored = service::store_dataset(app, std::move(rec), replace);
  return json_response(stored.replaced ? 200 : 201, {{"id", stored.record.id},
                                                     {"name", stored.record.name},
                                                     {"n", stored.record.n},
                                                     {"covariates", set.covariates},
                                                     {"labels", labels},
                                                     {"created_at", stored.record.created_at}});
}

Response list_measurements(service::App& app) {
  json out = json::array();
  for (const auto& d : service::list_datasets(app))
    out.push_back({{"id", d.id},
                   {"name", d.name},
                   {"format", d.format},
                   {"n", d.n},
                   {"columns", json::parse(d.columns_json)},
                   {"created_at", d.created_at}});
  return json_response(200, {{"datasets", out}});
}

// One dataset's rows as the model reads them, column by column: aor_deg, froude, rpm, mu_s, mu_r,
// drum_diameter_m, aor_sd_deg (when given), every covariate, and the label columns.
Response get_measurement(service::App& app, const std::string& name) {
  const StoredDataset l = load_dataset(app, name, "name");
  std::vector<std::string> variables = {"aor_deg", "froude", "rpm",
                                        "mu_s",    "mu_r",   "drum_diameter_m"};
  if (l.set.sd_given) variables.push_back("aor_sd_deg");
  variables.insert(variables.end(), l.set.covariates.begin(), l.set.covariates.end());
  json columns = json::object();
  for (const std::string& v : variables) {
    json values = json::array();
    for (const model::Observation& o : l.set.rows) {
      if (v == "aor_deg")
        values.push_back(o.aor_deg);
      else if (v == "aor_sd_deg")
        values.push_back(o.sd_deg);
      else
        values.push_back(*model::variable(o, v));
    }
    columns[v] = values;
  }
  json labels = json::object();
  for (const auto& [label, values] : l.set.labels) labels[label] = values;
  return json_response(200, {{"name", l.record.name},
                             {"n", l.set.size()},
                             {"covariates", l.set.covariates},
                             {"columns", columns},
                             {"labels", labels}});
}

Response delete_measurement(service::App& app, const std::string& name) {
  service::delete_dataset(app, name);
  return json_response(200, {{"name", name}, {"deleted", true}});
}

json measurements_body_schema() {
  using namespace schema;
  const Json cell = {{"type", Json::array({"number", "string"})}};
  Json rows = array(map_of(cell, "one measurement: numbers make numeric columns, strings labels"),
                    "the measurements, every row with the same keys");
  rows["minItems"] = 1;
  Json s = fields_schema(
      {name_field(), default_mu_s_field(), default_mu_r_field(), default_diameter_field()});
  s["properties"]["rows"] = rows;
  s["required"].push_back("rows");
  return s;
}

}  // namespace

void add_measurement_routes(Router& router, service::App& context) {
  service::App* c = &context;
  router.add({"POST",
              "/v1/measurements",
              [c](const Request& r) { return post_measurements(*c, r); },
              {"Store a named measured dataset (text/csv with ?name=, or JSON {name, rows})",
               {csv_name_param(), replace_param()},
               "Nothing is stored unless every row is valid; a name is used once (409) unless "
               "?replace=true, which replaces the stored dataset (200, same id) unless a model "
               "extension was found on it (409).",
               {200, 201, 409},
               {json_content(schema::ref("Dataset"))},
               {json_content(measurements_body_schema()),
                {"text/csv", schema::string(model::measurements_csv_format())}}},
              true});
  router.add({"GET",
              "/v1/measurements",
              [c](const Request&) { return list_measurements(*c); },
              {"List the stored measured datasets",
               {},
               "",
               {200},
               {json_content(schema::ref("DatasetList"))}},
              false});
  router.add({"GET",
              "/v1/measurements/{name}",
              [c](const Request& r) {
                return get_measurement(*c, r.path_params.at("name"));
              },
              {"One stored dataset's rows, column by column, as the model reads them",
               {},
               "Speeds as both froude and rpm, every covariate, and the label columns.",
               {200, 404},
               {json_content(schema::ref("DatasetRows"))}},
              false});
  router.add({"DELETE",
              "/v1/measurements/{name}",
              [c](const Request& r) {
                return delete_measurement(*c, r.path_params.at("name"));
              },
              {"Delete a stored dataset",
               {},
               "Refused (409) when a stored model extension was found on the dataset: the "
               "extension's provenance names it.",
               {200, 404, 409},
               {json_content(schema::ref("DatasetDeleted"))}},
              true});
}

}  // namespace repose::api
