#include "api/diagnosis_routes.hpp"

#include <memory>
#include <set>
#include <sstream>

#include "api/csv_table.hpp"
#include "api/diagnosis_json.hpp"
#include "api/diagnosis_limits.hpp"
#include "api/error.hpp"
#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/measurements_csv.hpp"
#include "api/presets.hpp"
#include "api/query.hpp"
#include "api/results_dataset.hpp"
#include "engine/drum/spec.hpp"
#include "model/diagnosis.hpp"
#include "model/diagnosis_cost.hpp"
#include "model/model_json.hpp"
#include "model/reference_models.hpp"
#include "service/refit/publish.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

// --- the parameters and fields the handlers read, and the OpenAPI document lists -------------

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
// Values for every row when the data has no such column.
const ParamDoc& default_mu_s_field() {
  static const ParamDoc p{.name = "mu_s",
                          .type = ParamType::kNumber,
                          .description = "sliding friction of every row without a mu_s column",
                          .min = 0.0,
                          .max = 10.0};
  return p;
}
const ParamDoc& default_mu_r_field() {
  static const ParamDoc p{.name = "mu_r",
                          .type = ParamType::kNumber,
                          .description = "rolling friction of every row without a mu_r column",
                          .min = 0.0,
                          .max = 10.0};
  return p;
}
const ParamDoc& default_diameter_field() {
  static const ParamDoc p{.name = "drum_diameter_m",
                          .type = ParamType::kNumber,
                          .description = "drum diameter of every row without such a column, m",
                          .min = 1e-3,
                          .max = 10.0,
                          .fallback = model::kPaperDrumDiameterM};
  return p;
}

std::vector<std::string> baseline_names() {
  std::vector<std::string> names = {"refit", "current"};
  for (const auto& n : model::reference_model_names()) names.push_back(n);
  return names;
}
const ParamDoc& dataset_param() {
  static const ParamDoc p{
      .name = "dataset", .description = "a stored dataset's name (this or results is required)"};
  return p;
}
// A preset's stored simulation results as the data (api/results_dataset.hpp).
const ParamDoc& results_param() {
  static const ParamDoc p = [] {
    ParamDoc d = preset_param_doc(
        "diagnose the stored results of this preset instead of a dataset: the model's own "
        "simulations as the data",
        std::nullopt);
    d.name = "results";
    return d;
  }();
  return p;
}
const ParamDoc& baseline_param() {
  static const ParamDoc p{.name = "baseline",
                          .description =
                              "the model the residuals are taken from: refit (the "
                              "base form refit to the data), current (the preset's "
                              "answering model), or a reference model held fixed",
                          .values = baseline_names(),
                          .fallback = "refit"};
  return p;
}
const ParamDoc& diagnosis_preset_param() {
  static const ParamDoc p = preset_param_doc(
      "the preset `current` means, and the one an extension is stored for", PresetUse::kModel);
  return p;
}
const ParamDoc& alpha_param() {
  static const ParamDoc p{.name = "alpha",
                          .type = ParamType::kNumber,
                          .description = "family-wise false-discovery probability",
                          .min = 1e-9,
                          .max = 0.5,
                          .fallback = model::DiagnosisOptions{}.alpha};
  return p;
}
const ParamDoc& exclude_outliers_param() {
  static const ParamDoc p{.name = "exclude_outliers",
                          .type = ParamType::kBoolean,
                          .description =
                              "diagnose again without the rows whose residual from the final "
                              "model lies beyond 4 robust standard deviations (listed in "
                              "outliers, their rows in excluded_rows)",
                          .fallback = model::DiagnosisOptions{}.exclude_outliers};
  return p;
}
const std::vector<ParamDoc>& diagnosis_fields() {
  static const std::vector<ParamDoc> q = {dataset_param(),          results_param(),
                                          baseline_param(),          diagnosis_preset_param(),
                                          alpha_param(),             exclude_outliers_param()};
  return q;
}

bool is_csv(const Request& r) {
  return r.content_type.rfind("text/csv", 0) == 0;
}

// {"rows":[{column: number | string, ...}, ...], "mu_s"?, "mu_r"?, "drum_diameter_m"?}: every row
// has the same keys; numbers make numeric columns, strings label columns.
model::MeasurementSet measurements_from_json(const json& body) {
  if (!body.contains("rows") || !body.at("rows").is_array() || body.at("rows").empty())
    throw ApiError(400, "bad_request", "rows must be a non-empty array of objects", "rows");
  const json& rows = body.at("rows");
  model::MeasurementColumns c;
  const json& first = rows.at(0);
  if (!first.is_object()) throw ApiError(400, "bad_request", "rows[0] is not an object", "rows");
  for (const auto& [key, value] : first.items()) {
    if (value.is_number()) {
      c.numeric_names.push_back(key);
      c.numeric.emplace_back();
    } else if (value.is_string()) {
      c.label_names.push_back(key);
      c.labels.emplace_back();
    } else {
      throw ApiError(400, "bad_request", "rows[0]." + key + " must be a number or a string", key);
    }
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const json& row = rows[i];
    const std::string where = "rows[" + std::to_string(i) + "]";
    if (!row.is_object() || row.size() != first.size())
      throw ApiError(400, "bad_request", where + " must have the same fields as rows[0]", where);
    for (std::size_t j = 0; j < c.numeric_names.size(); ++j) {
      const auto it = row.find(c.numeric_names[j]);
      if (it == row.end() || !it->is_number())
        throw ApiError(400, "bad_request", where + "." + c.numeric_names[j] + " must be a number",
                       c.numeric_names[j]);
      c.numeric[j].push_back(it->get<double>());
    }
    for (std::size_t j = 0; j < c.label_names.size(); ++j) {
      const auto it = row.find(c.label_names[j]);
      if (it == row.end() || !it->is_string())
        throw ApiError(400, "bad_request", where + "." + c.label_names[j] + " must be a string",
                       c.label_names[j]);
      c.labels[j].push_back(it->get<std::string>());
    }
    c.source_line.push_back(i + 1);  // 1-based row number in messages
  }
  model::MeasurementDefaults d;
  d.mu_s = json_optional_double(body, default_mu_s_field());
  d.mu_r = json_optional_double(body, default_mu_r_field());
  if (auto v = json_optional_double(body, default_diameter_field())) d.drum_diameter_m = *v;
  return model::measurements_from_columns(c, d);
}

// Parses a stored or posted dataset; bad input becomes a 400 naming line and column.
model::MeasurementSet parse_dataset(const std::string& format, const std::string& body) {
  try {
    if (format == "csv") return parse_measurements_csv(body);
    json j = parse_json_object(body);
    return measurements_from_json(j);
  } catch (const CsvError& e) {
    throw ApiError(400, "bad_csv", e.what(), e.column_name());
  } catch (const model::MeasurementError& e) {
    throw ApiError(400, "bad_measurements", e.what());
  }
}

struct Loaded {
  storage::DatasetRecord record;
  model::MeasurementSet set;
};

// `field` is what names the dataset in the request: the `dataset` parameter, or a path's {name}.
Loaded load_dataset(storage::MeasurementDatasets& store, const std::string& name,
                    const char* field = "dataset") {
  auto rec = store.get(name);
  if (!rec) throw ApiError(404, "not_found", "no dataset named '" + name + "'", field);
  Loaded l{*rec, parse_dataset(rec->format, rec->body)};
  l.set.name = name;
  return l;
}

// What a diagnosis reads: a stored dataset or a preset's stored results, exactly one of them.
struct DiagnosisData {
  model::MeasurementSet set;
  std::string name;                        // the dataset's name, or "results:PRESET"
  std::optional<std::string> results;      // the preset whose results these are
  std::optional<std::int64_t> dataset_id;  // a stored dataset's id
  std::vector<std::int64_t> result_ids;    // the stored results read
};

DiagnosisData diagnosis_data(ServiceContext& ctx, const std::optional<std::string>& dataset,
                             const std::optional<std::string>& results) {
  if (dataset.has_value() == results.has_value())
    throw ApiError(400, "bad_request", "give exactly one of dataset and results",
                   dataset ? "results" : "dataset");
  DiagnosisData d;
  if (dataset) {
    Loaded l = load_dataset(ctx.store.datasets(), *dataset);
    d.set = std::move(l.set);
    d.name = l.record.name;
    d.dataset_id = l.record.id;
    return d;
  }
  ResultsDataset r = results_dataset(ctx.store, *results);
  d.set = std::move(r.set);
  d.name = d.set.name;
  d.results = results;
  d.result_ids = std::move(r.result_ids);
  return d;
}

// refit, paper, paper-table4, or current (the model the preset answers predictions with now).
model::Baseline baseline_of(ServiceContext& ctx, const std::string& name,
                            const std::string& preset) {
  if (name == "refit") return model::refit_baseline();
  if (name == "current") {
    model::Baseline b = model::fixed_baseline(ctx.models.get(preset)->model);
    b.name = "current";
    return b;
  }
  if (auto m = model::reference_model(name)) return model::fixed_baseline(*m);
  throw ApiError(422, "out_of_range", "baseline must be " + one_of_text(baseline_names()),
                 "baseline");
}

// 422 too_costly naming both limits when the diagnosis would exceed either (api/diagnosis_limits).
void check_cost(const model::DiagnosisCost& cost) {
  if (cost.tests <= kMaxDiagnosisTests && cost.row_fits() <= kMaxDiagnosisRowFits) return;
  throw ApiError(422, "too_costly",
                 "this diagnosis would fit " + std::to_string(cost.tests) + " candidate tests to " +
                     std::to_string(cost.rows) + " rows, about " + std::to_string(cost.row_fits()) +
                     " row-fits (rows x (tests + rows)) per step; this server's limits are " +
                     std::to_string(kMaxDiagnosisTests) + " tests and " +
                     std::to_string(kMaxDiagnosisRowFits) +
                     " row-fits: store a dataset with fewer covariate columns or rows",
                 "dataset");
}

// The diagnosis, refused before any fit when too costly; it stops when req.stop is requested.
model::DiagnosisReport run_diagnosis(const model::MeasurementSet& set,
                                     const model::Baseline& baseline,
                                     model::DiagnosisOptions options, const Request& req) {
  try {
    check_cost(model::diagnosis_cost(set, baseline, options));
    options.stop = req.stop;
    return model::diagnose(set, baseline, options);
  } catch (const model::MeasurementError& e) {
    throw ApiError(422, "out_of_range", e.what(), "dataset");
  } catch (const model::DiagnosisStopped&) {
    throw ApiError(503, "cancelled",
                   "the diagnosis was stopped before it finished: its client went away or the "
                   "server is stopping; nothing was stored, retry");
  }
}

Response post_measurements(storage::MeasurementDatasets& store, const Request& req) {
  std::string name, format, body = req.body;
  if (is_csv(req)) {
    check_query_params(req, {csv_name_param()});
    const auto value = param_string(req, csv_name_param());
    if (!value || value->empty())
      throw ApiError(400, "bad_request", "a CSV dataset needs ?name=", "name");
    name = checked_label(*value, "name");
    format = "csv";
  } else {
    const json j = parse_json_object(req.body);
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
  storage::DatasetRecord rec{
      0, name, format, body, static_cast<std::int64_t>(set.size()), columns.dump(), ""};
  const auto stored = store.insert(rec);
  if (!stored)
    throw ApiError(409, "conflict", "a dataset named '" + name + "' exists already", "name");
  return json_response(201, {{"id", stored->id},
                             {"name", stored->name},
                             {"n", stored->n},
                             {"covariates", set.covariates},
                             {"labels", labels},
                             {"created_at", stored->created_at}});
}

Response list_measurements(storage::MeasurementDatasets& store) {
  json out = json::array();
  for (const auto& d : store.list())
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
Response get_measurement(storage::MeasurementDatasets& store, const std::string& name) {
  const Loaded l = load_dataset(store, name, "name");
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

Response get_diagnosis(ServiceContext& ctx, const Request& req) {
  check_query_params(req, diagnosis_fields());
  const auto dataset = param_string(req, dataset_param());
  const auto results = param_string(req, results_param());
  const std::string preset = param_string(req, diagnosis_preset_param())
                                 .value_or(diagnosis_preset_param().fallback.get<std::string>());
  const model::Baseline baseline = baseline_of(
      ctx,
      param_string(req, baseline_param()).value_or(baseline_param().fallback.get<std::string>()),
      preset);
  model::DiagnosisOptions opt;
  if (auto a = param_optional_double(req, alpha_param())) opt.alpha = *a;
  opt.exclude_outliers = param_bool(req, exclude_outliers_param());
  const DiagnosisData l = diagnosis_data(ctx, dataset, results);
  json j = diagnosis_to_json(run_diagnosis(l.set, baseline, opt, req), opt);
  j["dataset"] = l.name;
  if (l.results) {
    j["results"] = *l.results;
    j["result_ids"] = l.result_ids;  // which stored result each row is (the dashboard's join)
  }
  return json_response(200, j);
}

Response post_extend(ServiceContext& ctx, const Request& req) {
  const json body = parse_json_object(req.body);
  std::set<std::string> names;
  for (const ParamDoc& f : diagnosis_fields()) names.insert(f.name);
  check_keys(body, names);
  const auto dataset = json_optional_string(body, dataset_param());
  const auto results = json_optional_string(body, results_param());
  const std::string preset = json_optional_string(body, diagnosis_preset_param())
                                 .value_or(diagnosis_preset_param().fallback.get<std::string>());
  const model::Baseline baseline =
      baseline_of(ctx,
                  json_optional_string(body, baseline_param())
                      .value_or(baseline_param().fallback.get<std::string>()),
                  preset);
  model::DiagnosisOptions opt;
  if (auto a = json_optional_double(body, alpha_param())) opt.alpha = *a;
  opt.exclude_outliers = json_bool(body, exclude_outliers_param());
  const DiagnosisData l = diagnosis_data(ctx, dataset, results);
  const model::DiagnosisReport rep = run_diagnosis(l.set, baseline, opt, req);
  const json diag = diagnosis_to_json(rep, opt);
  if (rep.effects.empty())
    throw ApiError(422, "no_effect", "no effect is clearly supported: " + rep.verdict, "dataset");

  // A stored dataset's extension is recorded with it; one fitted to the preset's own results is
  // a model version whose provenance says so (model_extensions rows name a dataset).
  storage::ExtensionRecord ext;
  ext.dataset_id = l.dataset_id.value_or(0);
  ext.baseline = rep.baseline;
  for (const auto& e : rep.effects) ext.term += (ext.term.empty() ? "" : "+") + e.candidate.term;
  ext.before_json = diag.at("before").dump();
  ext.after_json = diag.at("after").dump();
  ext.diagnosis_json = diag.dump();
  model::Model extended = rep.after_model;
  if (l.results)
    extended.provenance = "closed loop on the " + std::to_string(rep.n) + " stored results of " +
                          *l.results + ": " + ext.term;
  const service::Published published =
      service::publish_model(ctx.store, ctx.models, extended,
                             {preset, static_cast<std::int64_t>(rep.n), l.result_ids,
                              l.dataset_id ? &ext : nullptr});
  json answer = {{"model_version", published.version.id},
                 {"extension_id", l.dataset_id ? json(published.extension.id) : json(nullptr)},
                 {"preset", preset},
                 {"dataset", l.name},
                             {"baseline", rep.baseline},
                             {"effect", diag.at("effect")},
                             {"effects", diag.at("effects")},
                             {"before", diag.at("before")},
                             {"after", diag.at("after")},
                             {"remaining", diag.at("remaining")},
                             {"outliers", diag.at("outliers")},
                 {"excluded_rows", diag.at("excluded_rows")},
                 {"model", model::model_to_json(extended)}};
  if (l.results) answer["results"] = *l.results;
  return json_response(201, answer);
}

// What the routes that diagnose say about their cost, in the OpenAPI document.
std::string diagnosis_cost_text() {
  return "Refused with 422 too_costly (field dataset) before any fit when the dataset would need "
         "more than " +
         std::to_string(kMaxDiagnosisTests) + " candidate tests or " +
         std::to_string(kMaxDiagnosisRowFits) +
         " row-fits (rows x (tests + rows)). Stops when its client closes the connection; "
         "answers 503 cancelled when the server stops first.";
}

// --- request body schemas, from the fields above -----------------------------------------------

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

std::string measurements_csv_format() {
  std::ostringstream drum;
  drum << model::MeasurementDefaults{}.drum_diameter_m;
  return "A header row, then one row per measurement: aor_deg in (0, 90) and rpm or froude (>= "
         "0; both must agree) required, mu_s and mu_r (>= 0) required, aor_sd_deg (> 0) and "
         "drum_diameter_m (> 0, default " +
         drum.str() +
         ") optional. Every other numeric column is a covariate, every text column "
         "a label.";
}

}  // namespace

void add_diagnosis_routes(Router& router, ServiceContext& context) {
  ServiceContext* c = &context;
  storage::MeasurementDatasets* datasets = &context.store.datasets();
  router.add({"POST",
              "/v1/measurements",
              [datasets](const Request& r) { return post_measurements(*datasets, r); },
              {"Store a named measured dataset (text/csv with ?name=, or JSON {name, rows})",
               {csv_name_param()},
               "Nothing is stored unless every row is valid; a name is used once (409).",
               {201, 409},
               {json_content(schema::ref("Dataset"))},
               {json_content(measurements_body_schema()),
                {"text/csv", schema::string(measurements_csv_format())}}},
              true});
  router.add({"GET",
              "/v1/measurements",
              [datasets](const Request&) { return list_measurements(*datasets); },
              {"List the stored measured datasets",
               {},
               "",
               {200},
               {json_content(schema::ref("DatasetList"))}},
              false});
  router.add({"GET",
              "/v1/measurements/{name}",
              [datasets](const Request& r) {
                return get_measurement(*datasets, r.path_params.at("name"));
              },
              {"One stored dataset's rows, column by column, as the model reads them",
               {},
               "Speeds as both froude and rpm, every covariate, and the label columns.",
               {200, 404},
               {json_content(schema::ref("DatasetRows"))}},
              false});
  router.add({"GET",
              "/v1/diagnosis",
              [c](const Request& r) { return get_diagnosis(*c, r); },
              {"Residual diagnosis of a stored dataset: the effects the model lacks, accepted one "
               "at a time, what remains, and outlying rows",
               diagnosis_fields(),
               diagnosis_cost_text(),
               {200, 404, 422, 503},
               {json_content(schema::ref("Diagnosis"))}},
              false,
              true});
  router.add({"POST",
              "/v1/model/extend",
              [c](const Request& r) { return post_extend(*c, r); },
              {"Turn the accepted effects of a dataset into a new model version of the preset",
               {},
               "422 no_effect when no effect is clearly supported (nothing is stored then). " +
                   diagnosis_cost_text(),
               {201, 404, 422, 503},
               {json_content(schema::ref("Extension"))},
               {json_content(fields_schema(diagnosis_fields()))}},
              true,
              true});
}

}  // namespace repose::api
