// Service-level routes: GET / and GET /assets/{name} (the dashboard in web/), GET /v1/health, GET
// /metrics (Prometheus text), GET /openapi.json. Add them last so the OpenAPI document sees every
// other route.
#pragma once

#include "api/router.hpp"
#include "api/service_context.hpp"

namespace repose::api {

void add_system_routes(Router& router, ServiceContext& context);

}  // namespace repose::api
