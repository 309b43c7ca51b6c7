#include "api/model_routes.hpp"

#include <cmath>

#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/model_params.hpp"
#include "service/predict.hpp"
#include "api/query.hpp"
#include "model/model_json.hpp"

namespace repose::api {
namespace {

// What answers for `preset`, in words: the paper reference model until the preset has a fit of
// its own, a pinned version, or the preset's newest fit.
std::string served_by(const service::ActiveModel& m, const std::string& preset, bool pinned) {
  const std::string version = "version " + std::to_string(m.version);
  if (pinned) return version + ", as model_version pins it, answers for preset " + preset;
  if (m.version == 0) {
    return "the paper's reference model (version 0: eq. 3 with its printed coefficients, for "
           "the paper's 0.14 m drum) answers for preset " +
           preset + ", which has no fit of its own yet";
  }
  return version + ", the newest fit for preset " + preset + ", answers for it";
}

// The facts of one version that GET /v1/model and GET /v1/model/versions both state, so they
// agree: version, preset (the one it was fitted for; null for version 0, which serves every
// preset without a fit), reference, form, model, n, chi2_dof, fitted_at.
nlohmann::json version_facts(const service::ActiveModel& m) {
  const bool reference = m.version == 0;
  const double chi2 = m.model.stats.chi2_dof;
  return {
      {"version", m.version},
      {"preset", reference ? nlohmann::json(nullptr) : nlohmann::json(m.preset)},
      {"reference", reference},
      {"form", m.model.form.name},
      {"model", m.model.name},
      {"n", m.model.stats.n},
      {"chi2_dof", std::isfinite(chi2) ? nlohmann::json(chi2) : nlohmann::json(nullptr)},
      {"fitted_at", m.fitted_at.empty() ? nlohmann::json(nullptr) : nlohmann::json(m.fitted_at)}};
}

Response get_model(service::App& app, const Request& request) {
  check_query_params(request, model_query());
  const auto [active, preset] = query_model(app, request);
  nlohmann::json j = model::model_to_json(active->model);
  const nlohmann::json facts = version_facts(*active);
  j["version"] = facts["version"];
  j["reference"] = facts["reference"];
  j["fitted_at"] = facts["fitted_at"];
  j["fitted_preset"] = facts["preset"];
  j["preset"] = preset;
  j["served_by"] =
      served_by(*active, preset, param_optional_int(request, version_param()).has_value());
  return json_response(200, j);
}

Response get_model_versions(service::App& app, const Request& request) {
  check_query_params(request, {versions_preset_param()});
  const std::string preset = param_string(request, versions_preset_param()).value_or("");
  nlohmann::json versions = nlohmann::json::array();
  versions.push_back(version_facts(*app.models.reference()));
  for (const auto& v : service::model_versions(app, preset)) {
    const nlohmann::json chi2 = std::isfinite(v.chi2_dof) ? nlohmann::json(v.chi2_dof) : nullptr;
    nlohmann::json model_name = nullptr;
    if (auto stored = nlohmann::json::parse(v.model_json, nullptr, false); stored.is_object())
      model_name = stored.value("model", nlohmann::json(nullptr));
    versions.push_back(
        {{"version", v.id},
         {"preset", v.preset},
         {"reference", false},
         {"form", v.form},
         {"model", model_name},
         {"coefficients", nlohmann::json::parse(v.coefficients_json, nullptr, false)},
         {"n", v.n},
         {"chi2_dof", chi2},
         {"result_ids", v.result_ids},
         {"fitted_at", v.fitted_at}});
  }
  return json_response(200, {{"versions", versions}});
}

}  // namespace

void add_model_routes(Router& router, service::App& app) {
  service::App* c = &app;
  router.add({"GET",
              "/v1/model",
              [c](const Request& r) { return get_model(*c, r); },
              {"The model answering predictions for a preset: version, form, coefficients, "
               "stderr, chi2_dof, n, domain, fitted_at",
               model_query(),
               "preset is the preset asked for (default paper); fitted_preset the one the "
               "version was fitted for (null for version 0, the paper reference model, which "
               "answers for every preset without a fit of its own); served_by says which in "
               "words. n, chi2_dof and fitted_at are the version's, as GET /v1/model/versions "
               "lists them.",
               {200, 404, 422},
               {json_content(schema::ref("Model"))}}});
  router.add({"GET",
              "/v1/model/versions",
              [c](const Request& r) { return get_model_versions(*c, r); },
              {"Every model version: 0 (the built-in paper model) and each stored fit",
               {versions_preset_param()},
               "",
               {200, 422},
               {json_content(schema::ref("ModelVersions"))}}});
  add_predict_routes(router, app);
  add_calibrate_route(router, app);
}

}  // namespace repose::api
