#include "api/system_routes.hpp"

#include <optional>

#include "api/error.hpp"
#include "api/json_schema.hpp"
#include "api/openapi.hpp"
#include "api/web_assets.hpp"

namespace repose::api {
namespace {

std::string executor_kind(service::App& app) {
  return app.hooks.executor_status ? app.hooks.executor_status().kind : "none";
}

nlohmann::json executor_json(service::App& app) {
  if (!app.hooks.executor_status) {
    return {{"kind", "none"},
            {"config", nlohmann::json::object()},
            {"submitted", 0},
            {"running", 0},
            {"pending", 0}};
  }
  const service::ExecutorStatus s = app.hooks.executor_status();
  nlohmann::json config = nlohmann::json::object();
  for (const auto& [name, value] : s.config) config[name] = value;
  return {{"kind", s.kind},
          {"config", config},
          {"submitted", s.submitted},
          {"running", s.running},
          {"pending", s.pending}};
}

// An embedded file of the dashboard, revalidated by its ETag on every use (Cache-Control:
// no-cache; the router answers 304 when the browser's copy is current).
Response asset_response(const WebAsset& asset) {
  Response r;
  r.content_type = std::string(media_type_of(asset.name));
  r.body = std::string(asset.body);
  r.etag = std::string(asset.etag);
  r.cache_control = "no-cache";
  return r;
}

std::string asset_names() {
  std::string names;
  for (const WebAsset& a : web_assets())
    if (a.name != "index.html") names += (names.empty() ? "" : ", ") + std::string(a.name);
  return names;
}

}  // namespace

void add_system_routes(Router& router, service::App& app, Metrics& metrics) {
  service::App* c = &app;
  Metrics* m = &metrics;
  router.add({"GET",
              "/",
              [](const Request&) { return asset_response(*find_web_asset("index.html")); },
              {"The dashboard (web/index.html): jobs and sweeps, one job's AoR trace and bed, "
               "the model's surface and intervals, measurements and diagnosis",
               {},
               "Fed by the public routes only; its scripts and the plotting library are "
               "/assets/{name}.",
               {200},
               {{"text/html", schema::string("the dashboard page")}}}});
  router.add({"GET",
              "/assets/{name}",
              [](const Request& request) {
                const std::string& name = request.path_params.at("name");
                const WebAsset* asset = name == "index.html" ? nullptr : find_web_asset(name);
                if (!asset) {
                  throw ApiError(404, "not_found",
                                 "no dashboard file '" + name + "' (files: " + asset_names() + ")",
                                 "name");
                }
                return asset_response(*asset);
              },
              {"A file of the dashboard: its scripts, style sheet and the vendored plotting "
               "library (Observable Plot, d3)",
               {},
               "Served from the binary with an ETag and Cache-Control: no-cache.",
               {200, 404},
               {{"text/javascript", schema::string("an ES module or the vendored library")},
                {"text/css", schema::string("the style sheet")}}}});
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
              [c, m](const Request&) {
                Response r;
                r.content_type = "text/plain; version=0.0.4";
                std::optional<service::ExecutorStatus> executor;
                if (c->hooks.executor_status) executor = c->hooks.executor_status();
                r.body =
                    m->render(c->store, c->hooks.busy_workers ? c->hooks.busy_workers() : 0,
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
