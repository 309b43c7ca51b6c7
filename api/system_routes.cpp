#include "api/system_routes.hpp"

#include "api/json_schema.hpp"
#include "api/openapi.hpp"
#include "repose/dashboard_html.hpp"

namespace repose::api {

void add_system_routes(Router& router, ServiceContext& ctx) {
  ServiceContext* c = &ctx;
  router.add({"GET",
              "/",
              [](const Request&) {
                Response r;
                r.content_type = "text/html; charset=utf-8";
                r.body = kDashboardHtml;
                return r;
              },
              {"Dashboard page (web/index.html): health, model, jobs, a predict form",
               {},
               "",
               {200},
               {{"text/html", schema::string("the dashboard page")}}}});
  router.add(
      {"GET",
       "/v1/health",
       [c](const Request&) {
         Response r;
         r.body = nlohmann::json{{"status", "ok"},
                                 {"version", c->engine_version},
                                 {"schema_version", c->store.schema_version()}}
                      .dump();
         return r;
       },
       {"Liveness and versions", {}, {}, {200}, {{"application/json", schema::ref("Health")}}}});
  router.add({"GET",
              "/metrics",
              [c](const Request&) {
                Response r;
                r.content_type = "text/plain; version=0.0.4";
                r.body = c->metrics.render(c->store,
                                           c->hooks.busy_workers ? c->hooks.busy_workers() : 0);
                return r;
              },
              {"Prometheus metrics: jobs by status, queue depth, request counts and latency, "
               "engine particle-steps/s",
               {},
               "",
               {200},
               {{"text/plain",
                 schema::string("Prometheus text exposition format 0.0.4: repose_jobs{status}, "
                                "repose_queue_depth, repose_workers_busy, "
                                "repose_http_requests_total{method,route,status}, "
                                "repose_http_request_duration_seconds, "
                                "repose_engine_particle_steps_per_second, "
                                "repose_refits_total")}}}});
  // Built per request from the table, so routes added after this one are listed too.
  const Router* table = &router;
  router.add({"GET",
              "/openapi.json",
              [c, table](const Request&) {
                Response r;
                r.body = openapi_document(*table, c->engine_version).dump();
                return r;
              },
              {"This document (OpenAPI 3.1)",
               {},
               "",
               {200},
               {{"application/json", schema::ref("OpenApiDocument")}}}});
}

}  // namespace repose::api
