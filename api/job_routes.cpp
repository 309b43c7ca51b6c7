#include "api/job_routes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "api/error.hpp"
#include "api/job_json.hpp"
#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/prediction_limits.hpp"
#include "api/query.hpp"
#include "api/spec_json.hpp"
#include "engine/drum_run.hpp"
#include "model/design.hpp"
#include "model/observation.hpp"

namespace repose::api {
namespace {

// --- the parameters and fields the handlers read, and the OpenAPI document lists -------------

std::vector<std::string> status_names() {
  std::vector<std::string> names;
  for (const auto s : storage::all_job_statuses()) names.emplace_back(storage::to_string(s));
  return names;
}

const ParamDoc& status_param() {
  static const ParamDoc p{
      .name = "status", .description = "only the jobs in this status", .values = status_names()};
  return p;
}
const ParamDoc& limit_param() {
  static const ParamDoc p = page_limit_param(kMaxPageSize, 100);
  return p;
}
const ParamDoc& offset_param() {
  static const ParamDoc p = page_offset_param("jobs to skip (newest first)");
  return p;
}
const std::vector<ParamDoc>& list_query() {
  static const std::vector<ParamDoc> q = {status_param(), limit_param(), offset_param()};
  return q;
}

const ParamDoc& force_field() {
  static const ParamDoc p{.name = "force",
                          .type = ParamType::kBoolean,
                          .description = "queue even when an identical spec was posted before",
                          .fallback = false};
  return p;
}

// The sweep designs, the design fields and the box a design samples (defaults: DesignBox's).
const std::vector<std::string>& design_names() {
  static const std::vector<std::string> names = {"paper-grid", "sobol", "lhs", "adaptive"};
  return names;
}
const ParamDoc& n_field() {
  static const ParamDoc p{.name = "n",
                          .type = ParamType::kInteger,
                          .description = "points to draw (not for paper-grid)",
                          .min = 1,
                          .max = static_cast<double>(kMaxSweepJobs)};
  return p;
}
const ParamDoc& seed_field() {
  static const ParamDoc p{.name = "seed",
                          .type = ParamType::kInteger,
                          .description = "seed of the design's sampler",
                          .min = 0,
                          .max = 1e18,
                          .fallback = 1};
  return p;
}

struct BoxField {
  ParamDoc doc;
  double model::DesignBox::*member;
};

const std::vector<BoxField>& box_fields() {
  static const std::vector<BoxField> fields = [] {
    const model::DesignBox d;
    auto field = [&d](const char* name, double lo, double hi, double model::DesignBox::*m) {
      return BoxField{
          {.name = name, .type = ParamType::kNumber, .min = lo, .max = hi, .fallback = d.*m}, m};
    };
    using B = model::DesignBox;
    return std::vector<BoxField>{field("rpm_lo", kPredictRpmMin, kPredictRpmMax, &B::rpm_lo),
                                 field("rpm_hi", kPredictRpmMin, kPredictRpmMax, &B::rpm_hi),
                                 field("mu_s_lo", 0, kPredictMuMax, &B::mu_s_lo),
                                 field("mu_s_hi", 0, kPredictMuMax, &B::mu_s_hi),
                                 field("mu_r_lo", 0, kPredictMuMax, &B::mu_r_lo),
                                 field("mu_r_hi", 0, kPredictMuMax, &B::mu_r_hi)};
  }();
  return fields;
}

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
  bool force = force_field().fallback.get<bool>();
  if (auto it = body->find(force_field().name); it != body->end()) {
    if (!it->is_boolean())
      throw ApiError(400, "bad_request", "force must be true or false", "force");
    force = it->get<bool>();
    body->erase(force_field().name);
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
  check_query_params(request, list_query());
  std::optional<storage::JobStatus> status;
  if (const auto name = param_string(request, status_param())) {
    status = storage::parse_job_status(*name);
  }
  const std::int64_t limit = param_int(request, limit_param());
  const std::int64_t offset = param_int(request, offset_param());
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
    std::set<std::string> names;
    for (const BoxField& f : box_fields()) names.insert(f.doc.name);
    check_keys(*it, names, "box.");
    for (const BoxField& f : box_fields()) {
      box.*f.member = json_optional_double(*it, f.doc, "box.").value_or(box.*f.member);
    }
    if (box.rpm_lo > box.rpm_hi || box.mu_s_lo > box.mu_s_hi || box.mu_r_lo > box.mu_r_hi) {
      throw ApiError(422, "out_of_range", "box: every _lo must not exceed its _hi", "box");
    }
  }
  std::vector<model::Observation> obs;
  if (kind == "paper-grid") {
    obs = model::paper_grid(drum_diameter_m);
  } else {
    const auto n = json_optional_int(body, n_field());
    if (!n) throw ApiError(400, "bad_request", "missing field n", "n");
    const auto seed = static_cast<std::uint64_t>(
        json_optional_int(body, seed_field()).value_or(seed_field().fallback.get<int>()));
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
      throw ApiError(422, "out_of_range", "design must be " + one_of_text(design_names()),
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

// --- request body schemas, from the fields above and the spec's field table -----------------

nlohmann::json job_body_schema() {
  nlohmann::json s = spec_json_schema();
  s["properties"][force_field().name] = param_schema(force_field());
  return s;
}

nlohmann::json sweep_body_schema() {
  using namespace schema;
  const Json spec = spec_json_schema();
  auto values = [&spec](const char* key) {
    Json s = array(spec["properties"][key]);
    s["minItems"] = 1;
    return s;
  };
  Json grid = object({{"mu_s", values("mu_s")}, {"mu_r", values("mu_r")}, {"rpm", values("rpm")}});
  grid["description"] =
      "every combination becomes a job, at most " + std::to_string(kMaxSweepJobs) + " in all";
  std::vector<ParamDoc> box;
  for (const BoxField& f : box_fields()) box.push_back(f.doc);
  const Json by_design = {{"if", {{"properties", {{"design", {{"const", design_names()[0]}}}}}}},
                          {"else", {{"required", {n_field().name}}}}};
  return {
      {"type", "object"},
      {"properties",
       {{"preset", spec["properties"]["preset"]},
        {"base", described(ref("Spec"), "spec fields every job of the sweep shares")},
        {force_field().name, param_schema(force_field())},
        {"grid", grid},
        {"design", one_of_strings(design_names(), "a design drawn over `box`")},
        {n_field().name, param_schema(n_field())},
        {seed_field().name, param_schema(seed_field())},
        {"box", described(fields_schema(box), "the sampled ranges (each _lo at most its _hi)")}}},
      {"additionalProperties", false},
      {"oneOf",
       {{{"required", {"grid"}},
         {"properties", {{"design", false}, {"n", false}, {"seed", false}, {"box", false}}}},
        {{"required", {"design"}}, {"properties", {{"grid", false}}}, {"allOf", {by_design}}}}}};
}

Content json_body(nlohmann::json schema) {
  return {"application/json", std::move(schema)};
}

}  // namespace

void add_job_routes(Router& router, ServiceContext& ctx) {
  ServiceContext* c = &ctx;
  const Content job = json_body(schema::ref("Job"));
  router.add({"POST",
              "/v1/jobs",
              [c](const Request& r) { return post_job(*c, r); },
              {"Queue a drum run: a preset plus spec overrides",
               {},
               "202 with the new job; 200 with the existing job when an identical resolved spec "
               "was posted before (\"force\": true queues it again). A run that may cost more "
               "particle-steps than the server's --max-job-particle-steps is refused (422 "
               "too_costly).",
               {200, 202, 422},
               {job},
               {json_body(job_body_schema())}},
              true});
  router.add({"GET",
              "/v1/jobs",
              [c](const Request& r) { return list_jobs(*c, r); },
              {"List jobs, newest first, with the total count",
               list_query(),
               "",
               {200, 422},
               {json_body(schema::ref("JobList"))}}});
  router.add({"GET",
              "/v1/jobs/{id}",
              [c](const Request& r) { return get_job(*c, r); },
              {"One job: status, progress, eta_s, result when done, error when failed",
               {},
               "",
               {200, 404},
               {job}}});
  router.add({"GET",
              "/v1/jobs/{id}/series",
              [c](const Request& r) { return get_series(*c, r); },
              {"AoR time series of a job (JSON, or CSV with Accept: text/csv)",
               {},
               "",
               {200, 404},
               {json_body(schema::ref("Series")),
                {"text/csv", schema::string("header t_s,aor_deg, then one row per sample")}}}});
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

void add_sweep_routes(Router& router, ServiceContext& ctx) {
  ServiceContext* c = &ctx;
  router.add({"POST",
              "/v1/sweeps",
              [c](const Request& r) { return post_sweep(*c, r); },
              {"Queue a sweep of jobs",
               {},
               "Either a grid (every combination of mu_s x mu_r x rpm) or a design (paper-grid, "
               "sobol, lhs, adaptive) of n points over a box; each job is the preset and base "
               "spec with that point. At most " +
                   std::to_string(kMaxSweepJobs) + " jobs.",
               {202, 422},
               {json_body(schema::ref("SweepCreated"))},
               {json_body(sweep_body_schema())}},
              true});
  router.add({"GET",
              "/v1/sweeps/{id}",
              [c](const Request& r) { return get_sweep(*c, r); },
              {"A sweep, its jobs, their per-status counts, overall progress and ETA",
               {},
               "",
               {200, 404},
               {json_body(schema::ref("Sweep"))}}});
}

}  // namespace repose::api
