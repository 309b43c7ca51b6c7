#include "api/system_routes.hpp"

#include <optional>

#include "api/json_schema.hpp"
#include "api/openapi.hpp"
#include "repose/dashboard_html.hpp"

namespace repose::api {
namespace {

std::string executor_kind(ServiceContext& ctx) {
  return ctx.hooks.executor_status ? ctx.hooks.executor_status().kind : "none";
}

nlohmann::json executor_json(ServiceContext& ctx) {
  if (!ctx.hooks.executor_status) {
    return {{"kind", "none"},
            {"config", nlohmann::json::object()},
            {"submitted", 0},
            {"running", 0},
            {"pending", 0}};
  }
  const service::ExecutorStatus s = ctx.hooks.executor_status();
  nlohmann::json config = nlohmann::json::object();
  for (const auto& [name, value] : s.config) config[name] = value;
  return {{"kind", s.kind},
          {"config", config},
          {"submitted", s.submitted},
          {"running", s.running},
          {"pending", s.pending}};
}

}  // namespace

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
                                 {"schema_version", c->store.schema_version()},
                                 {"executor", executor_kind(*c)}}
                      .dump();
         return r;
       },
       {"Liveness and versions", {}, {}, {200}, {{"application/json", schema::ref("Health")}}}});
  router.add({"GET",
              "/v1/executor",
              [c](const Request&) {
                Response r;
                r.body = executor_json(*c).dump();
                return r;
              },
              {"Where jobs run: the executor (local or slurm), its settings and its job counts",
               {},
               {},
               {200},
               {{"application/json", schema::ref("Executor")}}}});
  router.add({"GET",
              "/metrics",
              [c](const Request&) {
                Response r;
                r.content_type = "text/plain; version=0.0.4";
                std::optional<service::ExecutorStatus> executor;
                if (c->hooks.executor_status) executor = c->hooks.executor_status();
                r.body =
                    c->metrics.render(c->store, c->hooks.busy_workers ? c->hooks.busy_workers() : 0,
                                      executor ? &*executor : nullptr);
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
                                "repose_executor_jobs_submitted_total{executor}, "
                                "repose_executor_jobs_running{executor}, "
                                "repose_executor_jobs_pending{executor}, "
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
