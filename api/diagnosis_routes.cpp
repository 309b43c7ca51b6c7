#include "api/diagnosis_routes.hpp"

#include <memory>

#include "api/csv_table.hpp"
#include "api/diagnosis_json.hpp"
#include "api/error.hpp"
#include "api/json_response.hpp"
#include "api/measurements_csv.hpp"
#include "api/query.hpp"
#include "engine/drum_spec.hpp"
#include "model/diagnosis.hpp"
#include "model/model_json.hpp"
#include "model/reference_models.hpp"
#include "storage/measurement_store.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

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
  d.mu_s = json_optional_double(body, "mu_s", 0.0, 10.0);
  d.mu_r = json_optional_double(body, "mu_r", 0.0, 10.0);
  if (auto v = json_optional_double(body, "drum_diameter_m", 1e-3, 10.0)) d.drum_diameter_m = *v;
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

Loaded load_dataset(storage::MeasurementStore& store, const std::string& name) {
  auto rec = store.get_dataset(name);
  if (!rec) throw ApiError(404, "not_found", "no dataset named '" + name + "'", "dataset");
  Loaded l{*rec, parse_dataset(rec->format, rec->body)};
  l.set.name = name;
  return l;
}

std::string preset_or(const std::string& value) {
  for (const auto& p : engine::preset_names())
    if (p == value) return value;
  throw ApiError(422, "out_of_range", "preset must be one of paper, quick, tiny", "preset");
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
  throw ApiError(422, "out_of_range", "baseline must be one of refit, current, paper, paper-table4",
                 "baseline");
}

model::DiagnosisReport run_diagnosis(const model::MeasurementSet& set,
                                     const model::Baseline& baseline,
                                     const model::DiagnosisOptions& options) {
  try {
    return model::diagnose(set, baseline, options);
  } catch (const model::MeasurementError& e) {
    throw ApiError(422, "out_of_range", e.what(), "dataset");
  }
}

Response post_measurements(storage::MeasurementStore& store, const Request& req) {
  std::string name, format, body = req.body;
  if (is_csv(req)) {
    check_query_names(req, {"name"});
    const auto it = req.query.find("name");
    if (it == req.query.end() || it->second.empty())
      throw ApiError(400, "bad_request", "a CSV dataset needs ?name=", "name");
    name = checked_label(it->second, "name");
    format = "csv";
  } else {
    const json j = parse_json_object(req.body);
    check_keys(j, {"name", "rows", "mu_s", "mu_r", "drum_diameter_m"});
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
  const auto stored = store.insert_dataset(rec);
  if (!stored)
    throw ApiError(409, "conflict", "a dataset named '" + name + "' exists already", "name");
  return json_response(201, {{"id", stored->id},
                             {"name", stored->name},
                             {"n", stored->n},
                             {"covariates", set.covariates},
                             {"labels", labels},
                             {"created_at", stored->created_at}});
}

Response list_measurements(storage::MeasurementStore& store) {
  json out = json::array();
  for (const auto& d : store.list_datasets())
    out.push_back({{"id", d.id},
                   {"name", d.name},
                   {"format", d.format},
                   {"n", d.n},
                   {"columns", json::parse(d.columns_json)},
                   {"created_at", d.created_at}});
  return json_response(200, {{"datasets", out}});
}

Response get_diagnosis(ServiceContext& ctx, storage::MeasurementStore& store, const Request& req) {
  check_query_names(req, {"dataset", "baseline", "preset", "alpha"});
  const auto it = req.query.find("dataset");
  if (it == req.query.end()) throw ApiError(400, "bad_request", "dataset is required", "dataset");
  const Loaded l = load_dataset(store, it->second);
  const std::string preset =
      preset_or(req.query.count("preset") ? req.query.at("preset") : "paper");
  const model::Baseline baseline =
      baseline_of(ctx, req.query.count("baseline") ? req.query.at("baseline") : "refit", preset);
  model::DiagnosisOptions opt;
  if (auto a = query_optional_double(req, "alpha", 1e-9, 0.5)) opt.alpha = *a;
  json j = diagnosis_to_json(run_diagnosis(l.set, baseline, opt), opt);
  j["dataset"] = l.record.name;
  return json_response(200, j);
}

Response post_extend(ServiceContext& ctx, storage::MeasurementStore& store, const Request& req) {
  const json body = parse_json_object(req.body);
  check_keys(body, {"dataset", "baseline", "preset", "alpha"});
  if (!body.contains("dataset") || !body.at("dataset").is_string())
    throw ApiError(400, "bad_request", "dataset must be a string", "dataset");
  auto str = [&](const char* key, const char* fallback) {
    if (!body.contains(key)) return std::string(fallback);
    if (!body.at(key).is_string())
      throw ApiError(400, "bad_request", std::string(key) + " must be a string", key);
    return body.at(key).get<std::string>();
  };
  const Loaded l = load_dataset(store, body.at("dataset").get<std::string>());
  const std::string preset = preset_or(str("preset", "paper"));
  const model::Baseline baseline = baseline_of(ctx, str("baseline", "refit"), preset);
  model::DiagnosisOptions opt;
  if (auto a = json_optional_double(body, "alpha", 1e-9, 0.5)) opt.alpha = *a;
  const model::DiagnosisReport rep = run_diagnosis(l.set, baseline, opt);
  const json diag = diagnosis_to_json(rep, opt);
  if (!rep.accepted)
    throw ApiError(422, "no_effect", "no effect is clearly supported: " + rep.verdict, "dataset");

  const model::Model& m = rep.after_model;
  const json doc = model::model_to_json(m);
  storage::ModelVersionRecord version;
  version.preset = preset;
  version.form = m.form.name;
  version.coefficients_json = doc.at("coefficients").dump();
  version.covariance_json = doc.at("covariance").dump();
  version.stderr_json = doc.at("stderr").dump();
  version.chi2_dof = m.stats.chi2_dof;
  version.n = static_cast<std::int64_t>(rep.n);
  version.domain_json = doc.at("domain").dump();
  version.model_json = doc.dump();
  storage::ExtensionRecord ext;
  ext.dataset_id = l.record.id;
  ext.baseline = rep.baseline;
  ext.term = rep.candidates[*rep.accepted].candidate.term;
  ext.before_json = diag.at("before").dump();
  ext.after_json = diag.at("after").dump();
  ext.diagnosis_json = diag.dump();
  ext = store.insert_extension(&version, ext);

  auto active = std::make_shared<ActiveModel>();
  active->version = version.id;
  active->preset = preset;
  active->model = m;
  active->fitted_at = version.fitted_at;
  ctx.models.install(active);
  return json_response(201, {{"model_version", version.id},
                             {"extension_id", ext.id},
                             {"preset", preset},
                             {"dataset", l.record.name},
                             {"baseline", rep.baseline},
                             {"effect", diag.at("effect")},
                             {"before", diag.at("before")},
                             {"after", diag.at("after")},
                             {"model", doc}});
}

}  // namespace

void add_diagnosis_routes(Router& router, ServiceContext& context) {
  ServiceContext* c = &context;
  auto store = std::make_shared<storage::MeasurementStore>(context.store.path());
  router.add({"POST",
              "/v1/measurements",
              [store](const Request& r) { return post_measurements(*store, r); },
              {"Store a named measured dataset (text/csv with ?name=, or JSON {name, rows})",
               {{"name", "string", false, "dataset name (CSV bodies)"}},
               "application/json",
               {201, 400, 409}},
              true});
  router.add({"GET",
              "/v1/measurements",
              [store](const Request&) { return list_measurements(*store); },
              {"List the stored measured datasets", {}, "", {200}},
              false});
  router.add({"GET",
              "/v1/diagnosis",
              [c, store](const Request& r) { return get_diagnosis(*c, *store, r); },
              {"Residual diagnosis of a stored dataset and the effect the model lacks",
               {{"dataset", "string", true, "dataset name"},
                {"baseline", "string", false, "refit (default), current, paper, paper-table4"},
                {"preset", "string", false, "preset whose current model `current` means"},
                {"alpha", "number", false, "family-wise false-discovery probability"}},
               "",
               {200, 404, 422}},
              false});
  router.add({"POST",
              "/v1/model/extend",
              [c, store](const Request& r) { return post_extend(*c, *store, r); },
              {"Turn the accepted effect of a dataset into a new model version",
               {},
               "application/json",
               {201, 404, 422}},
              true});
}

}  // namespace repose::api
