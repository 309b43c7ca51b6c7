#include "api/job_routes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "api/error.hpp"
#include "api/job_json.hpp"
#include "api/json_response.hpp"
#include "api/query.hpp"
#include "api/spec_json.hpp"
#include "engine/drum_run.hpp"
#include "model/design.hpp"
#include "model/observation.hpp"

namespace repose::api {
namespace {

// A rejected spec as the API's error: `where` prefixes the field ("base.", "point 3: ").
ApiError spec_error(const SpecError& e, const std::string& where) {
  if (e.unknown_field) return ApiError(400, "unknown_field", where + e.message, where + e.field);
  if (e.out_of_range) return ApiError(422, "out_of_range", where + e.message, where + e.field);
  return ApiError(400, "invalid_spec", where + e.message, where + e.field);
}

// Validates one spec document (without "force") and turns it into a job to insert.
storage::NewJob new_job(const nlohmann::json& doc, double max_particle_steps,
                        const std::string& where = {}) {
  engine::DrumSpec spec;
  if (auto error = spec_from_json(doc, &spec)) throw spec_error(*error, where);
  if (const double cost = engine::max_particle_steps(spec); cost > max_particle_steps) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "this run may cost up to %.3g particle-steps (%lld particles), more than this "
                  "server's limit of %.3g per job: shorten duration_s/max_duration_s or use fewer "
                  "particles",
                  cost, static_cast<long long>(engine::estimated_particles(spec)),
                  max_particle_steps);
    throw ApiError(422, "too_costly", where + text, where + "duration_s");
  }
  storage::NewJob job;
  job.request_json = doc.dump();
  job.spec_json = spec_to_json(spec).dump();
  job.spec_hash = spec_hash(spec);
  job.preset = doc.contains("preset") && doc["preset"].is_string()
                   ? doc["preset"].get<std::string>()
                   : std::string("quick");
  return job;
}

bool read_force(nlohmann::json* body) {
  bool force = false;
  if (auto it = body->find("force"); it != body->end()) {
    if (!it->is_boolean())
      throw ApiError(400, "bad_request", "force must be true or false", "force");
    force = it->get<bool>();
    body->erase("force");
  }
  return force;
}

storage::JobRecord existing_job(ServiceContext& ctx, const Request& request) {
  auto job = ctx.store.get_job(path_id(request));
  if (!job) throw ApiError(404, "not_found", "no job " + request.path_params.at("id"), "id");
  return *job;
}

Response post_job(ServiceContext& ctx, const Request& request) {
  nlohmann::json body = parse_json_object(request.body);
  const bool force = read_force(&body);
  const storage::NewJob job = new_job(body, ctx.max_job_particle_steps);
  const auto inserted = ctx.store.insert_job(job, force);
  if (inserted.created && ctx.hooks.job_queued) ctx.hooks.job_queued();
  nlohmann::json out = job_to_json(inserted.job, std::nullopt);
  out["created"] = inserted.created;
  return json_response(inserted.created ? 202 : 200, out);
}

Response list_jobs(ServiceContext& ctx, const Request& request) {
  check_query_names(request, {"status", "limit", "offset"});
  std::optional<storage::JobStatus> status;
  if (auto it = request.query.find("status"); it != request.query.end()) {
    status = storage::parse_job_status(it->second);
    if (!status) {
      throw ApiError(422, "out_of_range",
                     "status must be one of queued, running, done, failed, cancelled", "status");
    }
  }
  const std::int64_t limit = query_int(request, "limit", 100, 1, kMaxPageSize);
  const std::int64_t offset = query_int(request, "offset", 0, 0, INT64_MAX / 2);
  nlohmann::json jobs = nlohmann::json::array();
  for (const auto& job : ctx.store.list_jobs(status, limit, offset)) {
    std::optional<storage::ResultRecord> result;
    if (job.status == storage::JobStatus::kDone) result = ctx.store.result_for_job(job.id);
    jobs.push_back(job_to_json(job, result));
  }
  const auto counts = ctx.store.count_jobs_by_status();
  std::int64_t total = 0;
  for (const auto& [s, n] : counts) {
    if (!status || s == *status) total += n;
  }
  return json_response(200,
                       {{"jobs", jobs}, {"total", total}, {"limit", limit}, {"offset", offset}});
}

Response get_job(ServiceContext& ctx, const Request& request) {
  const auto job = existing_job(ctx, request);
  std::optional<storage::ResultRecord> result;
  if (job.status == storage::JobStatus::kDone) result = ctx.store.result_for_job(job.id);
  return json_response(200, job_to_json(job, result));
}

Response get_series(ServiceContext& ctx, const Request& request) {
  const auto job = existing_job(ctx, request);
  const auto series = ctx.store.get_series(job.id);
  if (wants_csv(request.accept)) {
    Response r;
    r.content_type = "text/csv";
    r.body = series_to_csv(series);
    return r;
  }
  nlohmann::json out = series_to_json(series);
  out["job_id"] = job.id;
  out["status"] = std::string(storage::to_string(job.status));
  return json_response(200, out);
}

Response delete_job(ServiceContext& ctx, const Request& request) {
  const std::int64_t id = path_id(request);
  switch (ctx.store.request_cancel(id)) {
    case storage::Store::CancelOutcome::kNotFound:
      throw ApiError(404, "not_found", "no job " + std::to_string(id), "id");
    case storage::Store::CancelOutcome::kAlreadyFinished:
      throw ApiError(409, "conflict", "job " + std::to_string(id) + " has already finished", "id");
    case storage::Store::CancelOutcome::kRequested:
      if (ctx.hooks.cancel_running) ctx.hooks.cancel_running(id);
      return json_response(202, job_to_json(*ctx.store.get_job(id), std::nullopt));
    case storage::Store::CancelOutcome::kCancelled:
      break;
  }
  return json_response(200, job_to_json(*ctx.store.get_job(id), std::nullopt));
}

// --- sweeps -------------------------------------------------------------------------------------

std::vector<double> number_list(const nlohmann::json& grid, const std::string& key) {
  const std::string field = "grid." + key;
  auto it = grid.find(key);
  if (it == grid.end()) throw ApiError(400, "bad_request", "missing field " + field, field);
  if (!it->is_array() || it->empty()) {
    throw ApiError(400, "bad_request", field + " must be a non-empty array of numbers", field);
  }
  std::vector<double> out;
  for (const auto& v : *it) {
    if (!v.is_number()) throw ApiError(400, "bad_request", field + " must hold numbers", field);
    out.push_back(v.get<double>());
  }
  return out;
}

struct SweepPoint {
  double mu_s, mu_r, rpm;
};

std::vector<SweepPoint> design_points(ServiceContext& ctx, const nlohmann::json& body,
                                      const std::string& preset, double drum_diameter_m) {
  check_keys(body, {"preset", "base", "design", "n", "seed", "box", "force"});
  const std::string kind = body["design"].is_string() ? body["design"].get<std::string>() : "";
  model::DesignBox box;
  box.drum_diameter_m = drum_diameter_m;
  if (auto it = body.find("box"); it != body.end()) {
    if (!it->is_object()) throw ApiError(400, "bad_request", "box must be an object", "box");
    check_keys(*it, {"rpm_lo", "rpm_hi", "mu_s_lo", "mu_s_hi", "mu_r_lo", "mu_r_hi"}, "box.");
    box.rpm_lo = json_optional_double(*it, "rpm_lo", 0.1, 200, "box.").value_or(box.rpm_lo);
    box.rpm_hi = json_optional_double(*it, "rpm_hi", 0.1, 200, "box.").value_or(box.rpm_hi);
    box.mu_s_lo = json_optional_double(*it, "mu_s_lo", 0, 2, "box.").value_or(box.mu_s_lo);
    box.mu_s_hi = json_optional_double(*it, "mu_s_hi", 0, 2, "box.").value_or(box.mu_s_hi);
    box.mu_r_lo = json_optional_double(*it, "mu_r_lo", 0, 2, "box.").value_or(box.mu_r_lo);
    box.mu_r_hi = json_optional_double(*it, "mu_r_hi", 0, 2, "box.").value_or(box.mu_r_hi);
    if (box.rpm_lo > box.rpm_hi || box.mu_s_lo > box.mu_s_hi || box.mu_r_lo > box.mu_r_hi) {
      throw ApiError(422, "out_of_range", "box: every _lo must not exceed its _hi", "box");
    }
  }
  std::vector<model::Observation> obs;
  if (kind == "paper-grid") {
    obs = model::paper_grid(drum_diameter_m);
  } else {
    const auto n = json_optional_int(body, "n", 1, static_cast<std::int64_t>(kMaxSweepJobs));
    if (!n) throw ApiError(400, "bad_request", "missing field n", "n");
    const auto seed = static_cast<std::uint64_t>(
        json_optional_int(body, "seed", 0, 1'000'000'000'000'000).value_or(1));
    const auto count = static_cast<std::size_t>(*n);
    if (kind == "sobol") {
      obs = model::sobol_design(count, box, seed);
    } else if (kind == "lhs") {
      obs = model::latin_hypercube(count, box, seed);
    } else if (kind == "adaptive") {
      const auto active = ctx.models.get(preset);
      const auto candidates = model::sobol_design(1024, box, seed);
      obs = model::adaptive_next(active->model, candidates, count, 0.34);
    } else {
      throw ApiError(422, "out_of_range", "design must be one of paper-grid, sobol, lhs, adaptive",
                     "design");
    }
  }
  std::vector<SweepPoint> points;
  for (const auto& o : obs) {
    points.push_back({o.mu_s, o.mu_r, model::rpm_from_froude(o.froude, drum_diameter_m)});
  }
  return points;
}

Response post_sweep(ServiceContext& ctx, const Request& request) {
  nlohmann::json body = parse_json_object(request.body);
  const bool force = read_force(&body);
  nlohmann::json base = nlohmann::json::object();
  if (auto it = body.find("base"); it != body.end()) {
    if (!it->is_object()) throw ApiError(400, "bad_request", "base must be an object", "base");
    base = *it;
  }
  if (body.contains("preset")) base["preset"] = body["preset"];
  const std::string preset = base.contains("preset") && base["preset"].is_string()
                                 ? base["preset"].get<std::string>()
                                 : std::string("quick");
  // Validate the base alone first, so its errors name base fields.
  engine::DrumSpec base_spec;
  if (auto error = spec_from_json(base, &base_spec)) throw spec_error(*error, "base.");
  std::vector<SweepPoint> points;
  std::string kind;
  if (body.contains("grid")) {
    check_keys(body, {"preset", "base", "grid"});
    const auto& grid = body["grid"];
    if (!grid.is_object()) throw ApiError(400, "bad_request", "grid must be an object", "grid");
    check_keys(grid, {"mu_s", "mu_r", "rpm"}, "grid.");
    const auto ms = number_list(grid, "mu_s");
    const auto mr = number_list(grid, "mu_r");
    const auto rp = number_list(grid, "rpm");
    if (static_cast<double>(ms.size()) * mr.size() * rp.size() > kMaxSweepJobs) {
      throw ApiError(422, "out_of_range",
                     "a sweep may create at most " + std::to_string(kMaxSweepJobs) + " jobs",
                     "grid");
    }
    for (double r : rp)
      for (double s : ms)
        for (double m : mr) points.push_back({s, m, r});
    kind = "grid";
  } else if (body.contains("design")) {
    points = design_points(ctx, body, preset, base_spec.drum_diameter_m);
    kind = body["design"].get<std::string>();
  } else {
    throw ApiError(400, "bad_request", "a sweep needs either grid or design", "grid");
  }
  std::vector<storage::NewJob> jobs;
  for (std::size_t i = 0; i < points.size(); ++i) {
    nlohmann::json doc = base;
    doc["mu_s"] = points[i].mu_s;
    doc["mu_r"] = points[i].mu_r;
    doc["rpm"] = points[i].rpm;
    jobs.push_back(new_job(doc, ctx.max_job_particle_steps, "point " + std::to_string(i) + ": "));
  }
  nlohmann::json request_doc = body;
  request_doc["force"] = force;
  const auto sweep = ctx.store.create_sweep(kind, request_doc.dump(), jobs, force);
  if (ctx.hooks.job_queued) ctx.hooks.job_queued();
  return json_response(202, {{"id", sweep.id},
                             {"kind", sweep.kind},
                             {"created_at", sweep.created_at},
                             {"job_ids", sweep.job_ids}});
}

Response get_sweep(ServiceContext& ctx, const Request& request) {
  const std::int64_t id = path_id(request);
  const auto sweep = ctx.store.get_sweep(id);
  if (!sweep) throw ApiError(404, "not_found", "no sweep " + std::to_string(id), "id");
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& [s, n] : ctx.store.count_sweep_jobs_by_status(id)) {
    counts[std::string(storage::to_string(s))] = n;
  }
  // Overall progress: finished jobs count 1, running ones their own fraction. ETA: the longest
  // running job, then the queued ones at the sweep's mean run time, spread over the workers.
  const auto p = ctx.store.sweep_progress(id);
  const double progress =
      p.total > 0 ? (static_cast<double>(p.finished) + p.running_progress) / p.total : 1.0;
  nlohmann::json eta = nullptr;
  if (p.queued == 0 && p.running == 0) {
    eta = 0.0;
  } else if (p.mean_job_wall_s) {
    const int workers = std::max(1, ctx.workers);
    eta = p.running_max_eta_s.value_or(0.0) +
          std::ceil(static_cast<double>(p.queued) / workers) * *p.mean_job_wall_s;
  } else if (p.queued == 0 && p.running_max_eta_s) {
    eta = *p.running_max_eta_s;
  }
  return json_response(200,
                       {{"id", sweep->id},
                        {"kind", sweep->kind},
                        {"created_at", sweep->created_at},
                        {"total", sweep->job_ids.size()},
                        {"counts", counts},
                        {"progress", progress},
                        {"eta_s", eta},
                        {"job_ids", sweep->job_ids},
                        {"request", nlohmann::json::parse(sweep->request_json, nullptr, false)}});
}

}  // namespace

void add_job_routes(Router& router, ServiceContext& ctx) {
  ServiceContext* c = &ctx;
  router.add({"POST",
              "/v1/jobs",
              [c](const Request& r) { return post_job(*c, r); },
              {"Queue a drum run: preset (paper|quick|tiny) plus spec overrides; \"force\": true "
               "queues even when an identical spec exists",
               {},
               "application/json",
               {200, 202, 400, 422}},
              true});
  router.add({"GET",
              "/v1/jobs",
              [c](const Request& r) { return list_jobs(*c, r); },
              {"List jobs, newest first",
               {{"status", "string", false, "queued|running|done|failed|cancelled"},
                {"limit", "integer", false, "1..1000, default 100"},
                {"offset", "integer", false, "default 0"}},
               "",
               {200, 422}}});
  router.add({"GET",
              "/v1/jobs/{id}",
              [c](const Request& r) { return get_job(*c, r); },
              {"One job: status, progress, eta_s, result when done, error when failed",
               {},
               "",
               {200, 404}}});
  router.add({"GET",
              "/v1/jobs/{id}/series",
              [c](const Request& r) { return get_series(*c, r); },
              {"AoR time series of a job (JSON, or CSV with Accept: text/csv)",
               {},
               "",
               {200, 404},
               {"application/json", "text/csv"}}});
  router.add({"DELETE",
              "/v1/jobs/{id}",
              [c](const Request& r) { return delete_job(*c, r); },
              {"Cancel a job (a running one stops within 1 s)", {}, "", {200, 202, 404, 409}},
              true});
}

void add_sweep_routes(Router& router, ServiceContext& ctx) {
  ServiceContext* c = &ctx;
  router.add({"POST",
              "/v1/sweeps",
              [c](const Request& r) { return post_sweep(*c, r); },
              {"Queue a sweep: {\"grid\":{\"mu_s\":[..],\"mu_r\":[..],\"rpm\":[..]}} or "
               "{\"design\":\"paper-grid|sobol|lhs|adaptive\",\"n\":N}, with \"preset\" and "
               "\"base\" spec overrides",
               {},
               "application/json",
               {202, 400, 422}},
              true});
  router.add({"GET",
              "/v1/sweeps/{id}",
              [c](const Request& r) { return get_sweep(*c, r); },
              {"A sweep, its jobs and their per-status counts", {}, "", {200, 404}}});
}

}  // namespace repose::api
