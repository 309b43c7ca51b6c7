// Routes of sweeps, which queue many jobs at once: POST /v1/sweeps (a grid, or a design of n
// points over a box), GET /v1/sweeps (the newest ones, each with its counts, progress and ETA)
// GET /v1/sweeps/{id} (its jobs, per-status counts, progress and ETA) and DELETE /v1/sweeps/{id}
// (api/sweep_cancel.hpp): the adapter of service/sweeps.hpp.
#pragma once

#include "api/router.hpp"
#include "service/app.hpp"
#include "service/sweeps.hpp"

namespace repose::api {

using service::kMaxSweepJobs;  // most jobs one sweep may create
// Most sweeps one GET /v1/sweeps answer lists.
inline constexpr std::int64_t kMaxSweepListSize = 100;

void add_sweep_routes(Router& router, service::App& context);

}  // namespace repose::api
