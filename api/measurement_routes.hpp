// The routes of stored measured datasets: POST /v1/measurements (store a named dataset, CSV or
// JSON), GET /v1/measurements (list them) and GET /v1/measurements/{name} (one dataset's rows as
// the model reads them). Handlers are plain functions of the request; safe from many threads.
#pragma once

#include "api/router.hpp"
#include "service/app.hpp"

namespace repose::api {

void add_measurement_routes(Router& router, service::App& context);

}  // namespace repose::api
