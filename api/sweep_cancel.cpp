#include "api/sweep_cancel.hpp"

#include <string>

#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/query.hpp"
#include "service/sweeps.hpp"

namespace repose::api {
namespace {

Response delete_sweep(service::App& app, const Request& request) {
  const std::int64_t id = path_id(request);
  const service::SweepCancelled c = service::cancel_sweep(app, id);
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& [s, n] : c.counts) counts[std::string(names::name_of(s))] = n;
  return json_response(c.stopping > 0 ? 202 : 200, {{"id", id},
                                                    {"cancelled", c.cancelled},
                                                    {"stopping", c.stopping},
                                                    {"finished", c.finished},
                                                    {"counts", counts}});
}

nlohmann::json cancelled_schema() {
  using namespace schema;
  Json counts = map_of(integer(),
                       "the sweep's jobs per status afterwards (statuses with none "
                       "are left out)");
  return object({{"id", integer()},
                 {"cancelled", integer("queued jobs cancelled at once")},
                 {"stopping", integer("running jobs asked to stop (each within 1 s)")},
                 {"finished", integer("jobs already done, failed or cancelled, left as they were")},
                 {"counts", counts}});
}

}  // namespace

void add_sweep_cancel_route(Router& router, service::App& app) {
  service::App* c = &app;
  router.add({"DELETE",
              "/v1/sweeps/{id}",
              [c](const Request& r) { return delete_sweep(*c, r); },
              {"Cancel a sweep's jobs",
               {},
               "Each of the sweep's jobs as DELETE /v1/jobs/{id} would: queued ones are "
               "cancelled at once, running ones stop within 1 s, finished ones are left alone. "
               "200, or 202 while some are stopping. A job the sweep reused from an identical "
               "earlier post is cancelled too. The sweep itself stays listed.",
               {200, 202, 404},
               {json_content(cancelled_schema())}},
              true,
              true});  // one write per job: up to service::kMaxSweepJobs of them
}

}  // namespace repose::api
