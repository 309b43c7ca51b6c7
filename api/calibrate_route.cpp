// POST /v1/calibrate: the friction locus and the chosen (mu_s, mu_r) from AoR measured at
// several speeds, sent as a list or named as a stored dataset.
#include <set>

#include "api/error.hpp"
#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/model_params.hpp"
#include "api/model_routes.hpp"
#include "api/query.hpp"
#include "api/stored_dataset.hpp"
#include "service/calibrate.hpp"

namespace repose::api {
namespace {

const ParamDoc& calibrate_dataset_field() {
  static const ParamDoc p{.name = "dataset",
                          .description =
                              "a stored measured dataset (POST /v1/measurements) to calibrate "
                              "from instead of measurements: its rows' speed, aor_deg, "
                              "aor_sd_deg (default 0.5 when it has none), drum_diameter_m and "
                              "covariates; its mu_s and mu_r are what is found, not read",
                          .pattern = kLabelPattern};
  return p;
}

// The measurements of the body's list, in the drum of diameter d.
std::vector<model::Observation> listed_measurements(const nlohmann::json& list, double d,
                                                    const std::vector<std::string>& covariates) {
  if (!list.is_array() || list.empty()) {
    throw ApiError(400, "bad_request",
                   "measurements must be a non-empty array of {rpm, aor_deg, aor_sd_deg}",
                   "measurements");
  }
  if (list.size() > kMaxBatchPoints) {
    throw ApiError(422, "out_of_range",
                   "at most " + std::to_string(kMaxBatchPoints) + " measurements", "measurements");
  }
  // A model with covariate terms reads them at every measurement, as a prediction does.
  std::set<std::string> allowed(covariates.begin(), covariates.end());
  for (const ParamDoc* f : {&rpm_param(), &aor_param(), &sd_field()}) allowed.insert(f->name);
  std::vector<model::Observation> measured;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& m = list[i];
    const std::string where = "measurements[" + std::to_string(i) + "].";
    if (!m.is_object()) {
      throw ApiError(400, "bad_request", where + " must be an object", "measurements");
    }
    check_keys(m, allowed, where);
    model::Observation o = query_point(0, 0, json_double(m, rpm_param(), where), d);
    o.aor_deg = json_double(m, aor_param(), where);
    o.sd_deg =
        json_optional_double(m, sd_field(), where).value_or(sd_field().fallback.get<double>());
    const ParamDoc& range = covariates_param();
    for (const auto& name : covariates) {
      o.covariates[name] = json_double(m, name, *range.min, *range.max, where);
    }
    measured.push_back(o);
  }
  return measured;
}

nlohmann::json locus_point_json(const model::LocusPoint& p) {
  return {{"mu_s", p.mu_s},
          {"mu_r", p.mu_r},
          {"mu_r_lo", p.mu_r_lo},
          {"mu_r_hi", p.mu_r_hi},
          {"chi2", p.chi2}};
}

Response post_calibrate(service::App& app, const Request& request) {
  const nlohmann::json body = parse_json_object(request.body);
  check_keys(body, {preset_param().name, version_param().name, "measurements",
                    calibrate_dataset_field().name, diameter_param().name, prior_field().name});
  const service::Answering answering = body_model(app, body);
  const auto& [active, preset] = answering;
  const double prior_mu_s =
      json_optional_double(body, prior_field()).value_or(prior_field().fallback.get<double>());
  const auto dataset = json_optional_string(body, calibrate_dataset_field());
  const bool listed = body.contains("measurements");
  if (dataset.has_value() == listed) {
    throw ApiError(400, "bad_request", "give exactly one of measurements and dataset",
                   listed ? "dataset" : "measurements");
  }
  const auto covariates = covariate_names(active->model);
  std::vector<model::Observation> measured;
  if (dataset) {
    checked_label(*dataset, "dataset");
    if (body.contains(diameter_param().name)) {
      throw ApiError(400, "bad_request",
                     "drum_diameter_m applies to a measurements list; a dataset's rows carry "
                     "their own (its drum_diameter_m column or default)",
                     diameter_param().name);
    }
    measured = service::dataset_measurements(load_dataset(app, *dataset).set, covariates,
                                             sd_field().fallback.get<double>(), kMaxBatchPoints);
  } else {
    const double d = json_optional_double(body, diameter_param()).value_or(preset_diameter(preset));
    measured = listed_measurements(body.at("measurements"), d, covariates);
  }
  const auto c = service::calibrate(answering, measured, prior_mu_s);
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
                        {"warnings", c.warnings},
                        {"locus", locus}};
  out["chosen"] = c.found ? locus_point_json(c.chosen) : nlohmann::json(nullptr);
  out["dataset"] = dataset ? nlohmann::json(*dataset) : nlohmann::json(nullptr);
  return json_response(200, out);
}

nlohmann::json calibrate_body_schema() {
  using namespace schema;
  Json measurement = fields_schema({rpm_param(), aor_param(), sd_field()});
  measurement["additionalProperties"] =
      described(param_schema(covariates_param())["additionalProperties"],
                "a covariate the model's extra terms read, required when it has such terms");
  Json measurements =
      array(measurement, "AoR measured at drum speeds, in the drum of drum_diameter_m");
  measurements["minItems"] = 1;
  measurements["maxItems"] = kMaxBatchPoints;
  Json s = fields_schema({preset_param(), version_param(), diameter_param(), prior_field(),
                          calibrate_dataset_field()});
  s["properties"]["measurements"] = measurements;
  s["oneOf"] = {{{"required", {"measurements"}}, {"properties", {{"dataset", false}}}},
                {{"required", {"dataset"}},
                 {"properties", {{"measurements", false}, {diameter_param().name, false}}}}};
  return s;
}

}  // namespace

void add_calibrate_route(Router& router, service::App& app) {
  service::App* c = &app;
  router.add({"POST",
              "/v1/calibrate",
              [c](const Request& r) { return post_calibrate(*c, r); },
              {"Friction locus and chosen (mu_s, mu_r) from AoR measured at several speeds",
               {},
               "The measurements come as a list (in the drum of drum_diameter_m, default the "
               "preset's) or as a stored dataset's name (each row in its own drum); exactly "
               "one of the two. model_version pins the model (0: the paper model). warnings "
               "says what makes the result weak: a single measurement leaves dof 0, so nothing "
               "tests it.",
               {200, 404, 422},
               {json_content(schema::ref("Calibration"))},
               {json_content(calibrate_body_schema())}}});
}

}  // namespace repose::api
