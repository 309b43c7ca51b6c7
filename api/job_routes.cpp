#include "api/job_routes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "api/error.hpp"
#include "api/job_intake.hpp"
#include "api/job_json.hpp"
#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/page_cursor.hpp"
#include "api/presets.hpp"
#include "api/query.hpp"
#include "api/spec_schema.hpp"
#include "service/job_intake.hpp"
#include "service/jobs.hpp"

namespace repose::api {
namespace {

// --- the parameters and fields the handlers read, and the OpenAPI document lists -------------

const ParamDoc& status_param() {
  static const ParamDoc p{.name = "status",
                          .description = "only the jobs in this status",
                          .values = names::all_names<storage::JobStatus>()};
  return p;
}
const ParamDoc& job_limit_param() {
  static const ParamDoc p = page_limit_param(kMaxPageSize, 100);
  return p;
}
const ParamDoc& job_offset_param() {
  static const ParamDoc p = page_offset_param("jobs to skip (newest first)");
  return p;
}
const ParamDoc& label_param() {
  static const ParamDoc p{.name = "label",
                          .description = "only the jobs posted with this label",
                          .pattern = kLabelPattern};
  return p;
}
const ParamDoc& job_cursor_param() {
  static const ParamDoc p = page_cursor_param("older jobs");
  return p;
}
const std::vector<ParamDoc>& job_list_query() {
  static const std::vector<ParamDoc> q = {status_param(), label_param(), job_limit_param(),
                                          job_offset_param(), job_cursor_param()};
  return q;
}
const ParamDoc& wait_param() {
  static const ParamDoc p{
      .name = "wait_s",
      .type = ParamType::kNumber,
      .description = "long-poll: answer when the job has ended (done, failed or cancelled) or "
                     "after this many seconds, whichever comes first; no thread is held meanwhile",
      .min = 0,
      .max = kMaxWaitS};
  return p;
}

bool ended(service::JobStatus s) {
  return s == service::JobStatus::kDone || s == service::JobStatus::kFailed ||
         s == service::JobStatus::kCancelled;
}

service::JobView existing_job(service::App& app, const Request& request) {
  auto view = service::find_job(app, path_id(request));
  if (!view) throw ApiError(404, "not_found", "no job " + request.path_params.at("id"), "id");
  return *view;
}

Response post_job(service::App& app, const Request& request) {
  nlohmann::json body = parse_json_object(request.body);
  const auto key = idempotency_key(request, "jobs", body);
  const bool force = take_flag(&body, force_field());
  const bool warm_start = take_flag(&body, warm_start_field());
  const std::string label = take_label(&body);
  service::NewJob job = service::new_job(body, app.max_job_particle_steps);
  job.warm_start = warm_start;
  job.label = label;
  const auto submitted = service::submit_job(app, job, force, key ? &*key : nullptr);
  nlohmann::json out = job_to_json(submitted.job, std::nullopt);
  out["created"] = submitted.created;
  if (key) out["replayed"] = submitted.replayed;
  Response r = json_response(submitted.created ? 202 : 200, out);
  if (submitted.created) r.location = "/v1/jobs/" + std::to_string(submitted.job.id);
  return r;
}

Response list_jobs(service::App& app, const Request& request) {
  check_query_params(request, job_list_query());
  std::optional<service::JobStatus> status;
  if (const auto name = param_string(request, status_param())) {
    status = names::parse<storage::JobStatus>(*name);
  }
  service::JobQuery query;
  query.status = status;
  query.label = param_string(request, label_param()).value_or("");
  if (!query.label.empty()) query.label = checked_label(query.label, "label");
  query.limit = param_int(request, job_limit_param());
  query.offset = param_int(request, job_offset_param());
  query.before_id = param_cursor(request, job_cursor_param());
  const service::JobPage page = service::list_jobs(app, query);
  nlohmann::json jobs = nlohmann::json::array();
  for (const auto& view : page.jobs) jobs.push_back(job_to_json(view.job, view.result));
  return json_response(200, {{"jobs", jobs},
                             {"total", page.total},
                             {"limit", query.limit},
                             {"offset", query.offset},
                             {"next_cursor", next_cursor_json(page.next_before_id)}});
}

Response get_job(service::App& app, const Request& request) {
  check_query_params(request, {wait_param()});
  const auto view = existing_job(app, request);
  if (const auto wait_s = param_optional_double(request, wait_param()); wait_s && !ended(view.job.status)) {
    const auto now = std::chrono::steady_clock::now();
    const auto deadline = request.wait_deadline.value_or(
        now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                  std::chrono::duration<double>(*wait_s)));
    if (now < deadline) {
      Response later;
      later.wait_until = deadline;
      return later;
    }
  }
  return json_response(200, job_to_json(view.job, view.result));
}

Response get_series(service::App& app, const Request& request) {
  const auto job = existing_job(app, request).job;
  const auto series = service::job_series(app, job.id);
  if (wants_csv(request.accept)) {
    Response r;
    r.content_type = "text/csv";
    r.body = series_to_csv(series);
    return r;
  }
  nlohmann::json out = series_to_json(series);
  out["job_id"] = job.id;
  out["status"] = std::string(names::name_of(job.status));
  return json_response(200, out);
}

Response get_snapshot(service::App& app, const Request& request) {
  const auto job = existing_job(app, request).job;
  nlohmann::json out = snapshot_to_json(service::job_snapshot(app, job.id));
  out["job_id"] = job.id;
  out["status"] = std::string(names::name_of(job.status));
  return json_response(200, out);
}

Response delete_job(service::App& app, const Request& request) {
  const service::Cancelled c = service::cancel_job(app, path_id(request));
  return json_response(c.stopping ? 202 : 200, job_to_json(c.job, std::nullopt));
}

// --- request body schemas, from the fields above and the spec's field table -----------------

nlohmann::json job_body_schema() {
  nlohmann::json s = spec_json_schema();
  s["properties"][force_field().name] = param_schema(force_field());
  s["properties"][warm_start_field().name] = param_schema(warm_start_field());
  s["properties"][label_field().name] = param_schema(label_field());
  s["required"] = {"preset"};
  return s;
}

}  // namespace

void add_job_routes(Router& router, service::App& app) {
  service::App* c = &app;
  const Content job = json_content(schema::ref("Job"));
  router.add({"POST",
              "/v1/jobs",
              [c](const Request& r) { return post_job(*c, r); },
              {"Queue a drum run: a preset plus spec overrides",
               {},
               "preset is required (400 bad_request listing every preset with its cost): a job "
               "never silently gets a fidelity. 202 with the new job; 200 with the existing job "
               "when an identical resolved spec "
               "was posted before (\"force\": true queues it again). A run that may cost more "
               "particle-steps than the server's --max-job-particle-steps is refused (422 "
               "too_costly). " +
                   idempotency_key_doc(),
               {200, 202, 422},
               {job},
               {json_content(job_body_schema())},
               {idempotency_key_header()}},
              true});
  router.add({"GET",
              "/v1/jobs",
              [c](const Request& r) { return list_jobs(*c, r); },
              {"List jobs, newest first, with the total count",
               job_list_query(),
               "Pages by cursor (next_cursor, null on the last page: pages do not shift as jobs "
               "arrive) or by offset; total counts the jobs matching status and label.",
               {200, 422},
               {json_content(schema::ref("JobList"))}}});
  router.add({"GET",
              "/v1/jobs/{id}",
              [c](const Request& r) { return get_job(*c, r); },
              {"One job: status, progress, eta_s, result when done, error when failed",
               {wait_param()},
               "With wait_s, a long-poll: the answer comes when the job ends or after wait_s "
               "seconds (at most " + std::to_string(static_cast<int>(kMaxWaitS)) +
                   ", below the server's 60 s timeouts), whichever is first; a client may ask "
                   "again at once.",
               {200, 404},
               {job}}});
  router.add({"GET",
              "/v1/jobs/{id}/series",
              [c](const Request& r) { return get_series(*c, r); },
              {"AoR time series of a job (JSON, or CSV with Accept: text/csv)",
               {},
               "",
               {200, 404},
               {json_content(schema::ref("Series")),
                {"text/csv", schema::string("header t_s,aor_deg, then one row per sample")}}}});
  router.add({"GET",
              "/v1/jobs/{id}/snapshot",
              [c](const Request& r) { return get_snapshot(*c, r); },
              {"The latest particle state of a job, for a picture of the bed",
               {},
               "Stored about every simulated second while the job rotates, and at its end (jobs "
               "run by the local executor; Slurm runs have none). Positions are in the drum's "
               "cross-section (x horizontal, z up, from the axis). Before the first one, t_s is "
               "null and the arrays are empty.",
               {200, 404},
               {json_content(schema::ref("Snapshot"))}}});
  router.add({"DELETE",
              "/v1/jobs/{id}",
              [c](const Request& r) { return delete_job(*c, r); },
              {"Cancel a job",
               {},
               "A queued job is cancelled at once (200), a running one stops within 1 s (202); "
               "a finished one is a 409.",
               {200, 202, 404, 409},
               {job}},
              true});
}

}  // namespace repose::api
