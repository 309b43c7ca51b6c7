#include "api/model_params.hpp"

#include <cstdio>

#include "api/error.hpp"
#include "api/presets.hpp"
#include "api/query.hpp"
#include "engine/drum/spec.hpp"
#include "model/invert.hpp"
#include "model/predict.hpp"
#include "quantities/input_ranges.hpp"

namespace repose::api {
namespace {

constexpr double kCovariateLimit = 1e12;  // covariates: any finite value of sane magnitude

}  // namespace

double preset_diameter(const std::string& preset) {
  engine::DrumSpec spec;
  engine::preset_spec(preset, &spec);
  return spec.drum_diameter_m;
}

// --- the parameters and fields the handlers read, and the OpenAPI document lists -------------

ParamDoc number(const char* name, double min, double max, const std::string& description,
                bool required) {
  return {.name = name,
          .type = ParamType::kNumber,
          .required = required,
          .description = description,
          .min = min,
          .max = max};
}

const ParamDoc& mu_s_param() {
  static const ParamDoc p = quantity_param(quantities::kMuS);
  return p;
}
const ParamDoc& mu_r_param() {
  static const ParamDoc p = quantity_param(quantities::kMuR);
  return p;
}
const ParamDoc& rpm_param() {
  static const ParamDoc p = quantity_param(quantities::kRpm);
  return p;
}
const ParamDoc& aor_param() {
  static const ParamDoc p = quantity_param(quantities::kAorDeg);
  return p;
}
const ParamDoc& diameter_param() {
  static const ParamDoc p = [] {
    std::string text = "drum diameter, m; default the preset's drum (";
    for (const auto& name : engine::preset_names()) {
      char v[32];
      std::snprintf(v, sizeof v, "%g", preset_diameter(name));
      text += (text.back() == '(' ? "" : ", ") + name + " " + v;
    }
    return quantity_param(quantities::kDrumDiameterM, false, text + ")");
  }();
  return p;
}
const ParamDoc& particle_d50_param() {
  static const ParamDoc p = quantity_param(
      quantities::kParticleD50M, false,
      "the powder's volume median particle diameter d50, m: when given, scale_up compares the "
      "drum-to-particle ratio D/d50 with the model's runs'");
  return p;
}
const ParamDoc& preset_param() {
  static const ParamDoc p =
      preset_param_doc("the fidelity whose current model answers", PresetUse::kModel);
  return p;
}
const ParamDoc& version_param() {
  static const ParamDoc p{.name = "model_version",
                          .type = ParamType::kInteger,
                          .description =
                              "answer with this stored version (0: the paper model) "
                              "instead of the preset's current one; 404 when unknown",
                          .min = 0,
                          .max = kMaxParamInteger};
  return p;
}
const ParamDoc& extrapolate_param() {
  static const ParamDoc p{.name = "extrapolate",
                          .type = ParamType::kBoolean,
                          .description =
                              "search every speed below the critical one (0 < Fr < "
                              "1), not only the model's fitted Froude domain",
                          .fallback = false};
  return p;
}
const ParamDoc& covariates_param() {
  static const ParamDoc p{
      .name = "covariates",
      .type = ParamType::kNumberMap,
      .description =
          "the covariates a model's extra terms read (e.g. humidity_pct=55), one "
          "number parameter each, named as in GET /v1/model form.terms[].x; "
          "required by such a model, refused by others",
      .min = -kCovariateLimit,
      .max = kCovariateLimit};
  return p;
}

const ParamDoc& versions_preset_param() {
  static const ParamDoc p =
      preset_param_doc("only the fits of this fidelity (default: all)", std::nullopt);
  return p;
}

const std::vector<ParamDoc>& model_query() {
  static const std::vector<ParamDoc> q = {preset_param(), version_param()};
  return q;
}
const std::vector<ParamDoc>& predict_query() {
  static const std::vector<ParamDoc> q = {
      mu_s_param(),   mu_r_param(),    rpm_param(),      diameter_param(),
      particle_d50_param(), preset_param(), version_param(), covariates_param()};
  return q;
}
const std::vector<ParamDoc>& predict_rpm_query() {
  static const std::vector<ParamDoc> q = {mu_s_param(),     mu_r_param(),        aor_param(),
                                          diameter_param(), extrapolate_param(), preset_param(),
                                          version_param(),  covariates_param()};
  return q;
}

const ParamDoc& prior_field() {
  static const ParamDoc p = [] {
    ParamDoc d = quantity_param(quantities::kPriorMuS, false,
                                "the sliding friction to choose on the locus, inside the searched "
                                "mu_s range (as `repose calibrate --prior-mu-s`)");
    d.fallback = model::CalibrateOptions{}.prior_mu_s;
    return d;
  }();
  return p;
}
const ParamDoc& sd_field() {
  static const ParamDoc p = [] {
    ParamDoc d =
        quantity_param(quantities::kAorSdDeg, false, "standard deviation of the measured AoR, deg");
    d.fallback = 0.5;
    return d;
  }();
  return p;
}

service::Answering query_model(service::App& app, const Request& request) {
  return service::answering_model(app, param_string(request, preset_param()),
                                  param_optional_int(request, version_param()),
                                  preset_param().fallback.get<std::string>());
}

service::Answering body_model(service::App& app, const nlohmann::json& body) {
  return service::answering_model(app, json_optional_string(body, preset_param()),
                                  json_optional_int(body, version_param()),
                                  preset_param().fallback.get<std::string>());
}

model::Observation query_point(double mu_s, double mu_r, double rpm, double diameter_m) {
  model::Observation o;
  o.mu_s = mu_s;
  o.mu_r = mu_r;
  o.drum_diameter_m = diameter_m;
  o.froude = model::froude_from_rpm(rpm, diameter_m);
  return o;
}

std::vector<std::string> covariate_names(const model::Model& m) {
  std::vector<std::string> names;
  for (const auto& v : model::extra_variables(m.form)) {
    if (!model::is_builtin_variable(v)) names.push_back(v);
  }
  return names;
}

void read_query_covariates(const Request& request, const std::vector<std::string>& names,
                           model::Observation* o) {
  const ParamDoc& range = covariates_param();
  for (const auto& name : names) {
    o->covariates[name] = query_double(request, name, *range.min, *range.max);
  }
}

}  // namespace repose::api
