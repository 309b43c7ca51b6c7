#include "api/diagnosis_routes.hpp"

#include <memory>
#include <set>
#include <sstream>

#include "api/diagnosis_advice.hpp"
#include "api/diagnosis_params.hpp"
#include "api/error.hpp"
#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/measurement_routes.hpp"
#include "api/query.hpp"
#include "api/stored_dataset.hpp"
#include "engine/drum/spec.hpp"
#include "model/assessment.hpp"
#include "model/diagnosis.hpp"
#include "model/model_json.hpp"
#include "model/reference_models.hpp"
#include "service/closed_loop/diagnosis_json.hpp"
#include "service/diagnose.hpp"
#include "service/diagnosis_limits.hpp"
#include "service/extend.hpp"

namespace repose::api {
namespace {

using nlohmann::json;
using service::diagnosis_to_json;
using service::error_figures_to_json;

using service::DiagnosisData;

// The data of a diagnosis: a stored dataset (parsed here) or a preset's stored results, exactly
// one of them.
DiagnosisData diagnosis_data(service::App& app, const std::optional<std::string>& dataset,
                             const std::optional<std::string>& results) {
  if (dataset.has_value() == results.has_value())
    throw ApiError(400, "bad_request", "give exactly one of dataset and results",
                   dataset ? "results" : "dataset");
  if (!dataset) return service::results_data(app, *results);
  StoredDataset l = load_dataset(app, *dataset);
  DiagnosisData d;
  d.set = std::move(l.set);
  d.name = l.record.name;
  d.dataset_id = l.record.id;
  return d;
}

// One diagnosis as asked, with what the advice needs to know of it.
struct Diagnosed : service::Diagnosis {
  DiagnosisSubject subject;
};

bool one_material(const model::MeasurementSet& set) {
  return model::distinct_count(set.values("mu_s")) == 1 &&
         model::distinct_count(set.values("mu_r")) == 1;
}

// Runs the use case (service::diagnose) on the data asked for; it stops when req.stop is
// requested.
Diagnosed diagnose(service::App& app, const std::optional<std::string>& dataset,
                   const std::optional<std::string>& results, const std::string& preset,
                   const std::string& baseline_name, model::DiagnosisOptions opt,
                   const Request& req) {
  opt.stop = req.stop;
  Diagnosed d{service::diagnose(app, preset, baseline_name, opt,
                                [&] { return diagnosis_data(app, dataset, results); }),
              {}};
  d.subject = {
      dataset, results, preset, d.serving->version, baseline_name, one_material(d.data.set)};
  return d;
}

// The diagnosis JSON with what it was run on and the comparison with the serving model.
json diagnosis_answer(const Diagnosed& d) {
  json j = diagnosis_to_json(d.report, d.options);
  j["dataset"] = d.data.name;
  if (d.data.results) {
    j["results"] = *d.data.results;
    j["result_ids"] = d.data.result_ids;  // which stored result each row is (the dashboard's join)
  }
  j["serving"] = serving_json(d.subject, d.assessment);
  j["next_step"] = next_step_json(d.subject, d.report, d.assessment, d.options);
  return j;
}

template <typename Read>
model::DiagnosisOptions options_of(Read read_alpha, bool exclude_outliers) {
  model::DiagnosisOptions opt;
  if (auto a = read_alpha()) opt.alpha = *a;
  opt.exclude_outliers = exclude_outliers;
  return opt;
}

Response get_diagnosis(service::App& app, const Request& req) {
  check_query_params(req, diagnosis_fields());
  const std::string preset = param_string(req, diagnosis_preset_param())
                                 .value_or(diagnosis_preset_param().fallback.get<std::string>());
  const std::string baseline =
      param_string(req, baseline_param()).value_or(baseline_param().fallback.get<std::string>());
  const auto opt = options_of([&] { return param_optional_double(req, alpha_param()); },
                              param_bool(req, exclude_outliers_param()));
  const Diagnosed d = diagnose(app, param_string(req, dataset_param()),
                               param_string(req, results_param()), preset, baseline, opt, req);
  return json_response(200, diagnosis_answer(d));
}

Response post_extend(service::App& app, const Request& req) {
  const json body = parse_json_object(req.body);
  std::set<std::string> names = {allow_refit_field().name};
  for (const ParamDoc& f : diagnosis_fields()) names.insert(f.name);
  check_keys(body, names);
  const std::string preset = json_optional_string(body, diagnosis_preset_param())
                                 .value_or(diagnosis_preset_param().fallback.get<std::string>());
  const std::string baseline = json_optional_string(body, baseline_param())
                                   .value_or(baseline_param().fallback.get<std::string>());
  const bool allow_refit = json_bool(body, allow_refit_field());
  const auto opt = options_of([&] { return json_optional_double(body, alpha_param()); },
                              json_bool(body, exclude_outliers_param()));
  const Diagnosed d =
      diagnose(app, json_optional_string(body, dataset_param()),
               json_optional_string(body, results_param()), preset, baseline, opt, req);
  const json diag = diagnosis_answer(d);
  const service::Adoption a = service::adopt(app, d, preset, allow_refit, diag);
  const service::DiagnosisData& l = d.data;
  const bool effects = a.adopted == service::Adopted::kEffects;
  json answer = {{"model_version", a.published.version.id},
                 {"extension_id", l.dataset_id ? json(a.published.extension.id) : json(nullptr)},
                 {"preset", preset},
                 {"dataset", l.name},
                 {"baseline", d.report.baseline},
                 {"adopted", effects ? "effects" : "refit"},
                 {"effect", diag.at("effect")},
                 {"effects", diag.at("effects")},
                 {"before", a.before},
                 {"after", a.after},
                 {"remaining", diag.at("remaining")},
                 {"outliers", diag.at("outliers")},
                 {"excluded_rows", diag.at("excluded_rows")},
                 {"serving", diag.at("serving")},
                 {"model", model::model_to_json(a.model)}};
  if (!effects) {
    answer["note"] =
        "a refit of the base parameters carries no term, so the preset's next refit to "
        "simulation results (when results land) fits the base form to those results again and "
        "replaces it: adopt it again then, or pin model_version " +
        std::to_string(a.published.version.id);
  }
  if (l.results) answer["results"] = *l.results;
  return json_response(201, answer);
}

// What the routes that diagnose say about their cost, in the OpenAPI document.
std::string diagnosis_cost_text() {
  return "Refused with 422 too_costly (field dataset) before any fit when the dataset would need "
         "more than " +
         std::to_string(service::kMaxDiagnosisTests) + " candidate tests or " +
         std::to_string(service::kMaxDiagnosisRowFits) +
         " row-fits (rows x (tests + rows)). Stops when its client closes the connection; "
         "answers 503 cancelled when the server stops first.";
}

// --- request body schemas, from the fields above -----------------------------------------------

json extend_body_schema() {
  std::vector<ParamDoc> fields = diagnosis_fields();
  fields.push_back(allow_refit_field());
  return fields_schema(fields);
}

}  // namespace

void add_diagnosis_routes(Router& router, service::App& context) {
  service::App* c = &context;
  add_measurement_routes(router, context);
  router.add({"GET",
              "/v1/diagnosis",
              [c](const Request& r) { return get_diagnosis(*c, r); },
              {"Residual diagnosis of a stored dataset: the effects the model lacks, accepted one "
               "at a time, what remains, and outlying rows",
               diagnosis_fields(),
               "By default against the model the preset answers predictions with (baseline "
               "current). Every answer compares the data with that serving model (serving: its "
               "version, error and a refit of its free parameters) and says what to do next in "
               "words, with the request that does it (next_step: extend, refit, calibrate or "
               "none). " +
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
               "The accepted effects become the new version (adopted: effects). When none is "
               "accepted, a refit of the serving model's free parameters to the data that "
               "predicts better by cross-validation (by min_cv_gain) becomes it instead "
               "(adopted: refit; unless allow_refit is false); its note says that the preset's "
               "next refit to simulation results replaces it. 422 no_effect when there is "
               "nothing to adopt (nothing is stored then). " +
                   diagnosis_cost_text(),
               {201, 404, 422, 503},
               {json_content(schema::ref("Extension"))},
               {json_content(extend_body_schema())}},
              true,
              true});
}

}  // namespace repose::api
