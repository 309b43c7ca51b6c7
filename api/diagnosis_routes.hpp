// The closed-loop routes: the stored measured datasets (api/measurement_routes.hpp, registered
// with these), GET /v1/diagnosis?dataset=... (residuals, the effects traced
// one at a time, what remains, outliers, error before and after) and POST /v1/model/extend (the
// accepted effects become one new model version of a preset, installed for predictions, with its
// before/after figures stored).
// Handlers are plain functions of the request; safe from many threads.
#pragma once

#include "api/router.hpp"
#include "service/app.hpp"

namespace repose::api {

void add_diagnosis_routes(Router& router, service::App& context);

}  // namespace repose::api
