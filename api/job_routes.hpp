// Routes of the job queue: POST/GET /v1/jobs, GET/DELETE /v1/jobs/{id}, GET /v1/jobs/{id}/series,
// and the sweeps that create many jobs at once: POST /v1/sweeps, GET /v1/sweeps/{id}.
#pragma once

#include "api/router.hpp"
#include "api/service_context.hpp"

namespace repose::api {

// Most jobs one sweep may create, and most jobs one listing page returns.
inline constexpr std::int64_t kMaxSweepJobs = 2000;
inline constexpr std::int64_t kMaxPageSize = 1000;

void add_job_routes(Router& router, ServiceContext& context);
void add_sweep_routes(Router& router, ServiceContext& context);

}  // namespace repose::api
