// Service-level routes: GET / and GET /assets/{name} (the dashboard in web/), GET /v1/health, GET
// /metrics (Prometheus text), GET /openapi.json. Add them last so the OpenAPI document sees every
// other route.
#pragma once

#include "api/metrics.hpp"
#include "api/router.hpp"
#include "service/app.hpp"

namespace repose::api {

// `metrics` answers GET /metrics (the requests the HTTP server counted).
void add_system_routes(Router& router, service::App& app, Metrics& metrics);

}  // namespace repose::api
