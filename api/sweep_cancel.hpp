// DELETE /v1/sweeps/{id}: cancels a sweep's jobs as DELETE /v1/jobs/{id} cancels one (queued ->
// cancelled at once, running ones asked to stop through service::Hooks::cancel_running, finished
// ones left alone) and answers what it did with the sweep's per-status counts afterwards.
// Stateless; thread-safe as the store and hooks it is given are.
#pragma once

#include "api/router.hpp"
#include "service/app.hpp"

namespace repose::api {

void add_sweep_cancel_route(Router& router, service::App& context);

}  // namespace repose::api
