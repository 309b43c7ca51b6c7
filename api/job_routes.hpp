// Routes of the job queue: POST/GET /v1/jobs, GET/DELETE /v1/jobs/{id}, GET /v1/jobs/{id}/series
// (sweeps, which queue many jobs at once, are in api/sweep_routes.hpp).
#pragma once

#include "api/router.hpp"
#include "service/app.hpp"

namespace repose::api {

// Most jobs one listing page returns.
inline constexpr std::int64_t kMaxPageSize = 1000;
// Longest long-poll (GET /v1/jobs/{id}?wait_s=), well below the server's 60 s timeouts
// (server/http_session.hpp kIdleTimeout).
inline constexpr double kMaxWaitS = 30;

void add_job_routes(Router& router, service::App& context);

}  // namespace repose::api
