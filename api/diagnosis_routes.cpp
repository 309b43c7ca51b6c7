#include "api/diagnosis_routes.hpp"

#include <memory>
#include <set>
#include <sstream>

#include "api/diagnosis_json.hpp"
#include "api/diagnosis_limits.hpp"
#include "api/error.hpp"
#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/measurement_routes.hpp"
#include "api/presets.hpp"
#include "api/query.hpp"
#include "api/results_dataset.hpp"
#include "api/stored_dataset.hpp"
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
    StoredDataset l = load_dataset(ctx.store.datasets(), *dataset);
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
  if (l.results) j["results"] = *l.results;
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

}  // namespace

void add_diagnosis_routes(Router& router, ServiceContext& context) {
  ServiceContext* c = &context;
  add_measurement_routes(router, context);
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
