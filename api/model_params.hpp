// The query parameters and body fields of the model routes (GET /v1/model, /v1/predict,
// /v1/predict/rpm, POST /v1/calibrate) with their documented ranges, and which stored model a
// request is answered with. Shared by the model routes; the ranges are the quantities' own
// (quantities/input_ranges.hpp), which jobs and the CLI read too.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/http_types.hpp"
#include "api/param_doc.hpp"
#include "service/app.hpp"
#include "service/predict.hpp"
#include "model/observation.hpp"

namespace repose::api {

double preset_diameter(const std::string& preset);  // the preset's drum, m

// A required (or optional) number parameter in [min, max].
ParamDoc number(const char* name, double min, double max, const std::string& description,
                bool required = true);

const ParamDoc& mu_s_param();
const ParamDoc& mu_r_param();
const ParamDoc& rpm_param();
const ParamDoc& aor_param();
const ParamDoc& diameter_param();  // drum_diameter_m, default the preset's drum
const ParamDoc& particle_d50_param();  // particle_d50_m, optional: the D/d50 of a scale-up
const ParamDoc& preset_param();
const ParamDoc& version_param();
const ParamDoc& extrapolate_param();
const ParamDoc& covariates_param();
const ParamDoc& versions_preset_param();
const std::vector<ParamDoc>& model_query();
const std::vector<ParamDoc>& predict_query();
const std::vector<ParamDoc>& predict_rpm_query();
// Fields of the calibration body and of its measurements.
const ParamDoc& prior_field();
const ParamDoc& sd_field();

// The model a request is answered with (service::answering_model), from the preset and
// model_version of the query or the body.
service::Answering query_model(service::App& app, const Request& request);
service::Answering body_model(service::App& app, const nlohmann::json& body);

model::Observation query_point(double mu_s, double mu_r, double rpm, double diameter_m);
// The covariates the model's extra terms read (e.g. humidity_pct), beyond the built-in variables:
// each is a further query parameter (or point field) of that name.
std::vector<std::string> covariate_names(const model::Model& m);
void read_query_covariates(const Request& request, const std::vector<std::string>& names,
                           model::Observation* o);

}  // namespace repose::api
