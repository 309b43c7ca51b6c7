// Routes of sweeps, which queue many jobs at once: POST /v1/sweeps (a grid, or a design of n
// points over a box), GET /v1/sweeps (the newest ones, each with its counts, progress and ETA)
// GET /v1/sweeps/{id} (its jobs, per-status counts, progress and ETA) and DELETE /v1/sweeps/{id}
// (api/sweep_cancel.hpp).
#pragma once

#include "api/router.hpp"
#include "service/app.hpp"

namespace repose::api {

// Most jobs one sweep may create.
inline constexpr std::int64_t kMaxSweepJobs = 2000;
// Most sweeps one GET /v1/sweeps answer lists.
inline constexpr std::int64_t kMaxSweepListSize = 100;

void add_sweep_routes(Router& router, service::App& context);

}  // namespace repose::api
