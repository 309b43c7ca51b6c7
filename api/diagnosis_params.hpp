// The query parameters and body fields of the closed-loop routes (GET /v1/diagnosis, POST
// /v1/model/extend), each the ParamDoc the handler reads it through and the OpenAPI document
// lists: what to diagnose (a stored dataset or a preset's results), the baseline (default
// current: the serving model held fixed), the preset, alpha, exclude_outliers, and extend's
// allow_refit. Static data; thread-safe.
#pragma once

#include <string>
#include <vector>

#include "api/param_doc.hpp"

namespace repose::api {

const ParamDoc& dataset_param();
const ParamDoc& results_param();
const ParamDoc& baseline_param();
const ParamDoc& allow_refit_field();
const ParamDoc& diagnosis_preset_param();
const ParamDoc& alpha_param();
const ParamDoc& exclude_outliers_param();
// Every field GET /v1/diagnosis reads (POST /v1/model/extend reads them and allow_refit).
const std::vector<ParamDoc>& diagnosis_fields();

}  // namespace repose::api
