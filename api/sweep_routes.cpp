#include "api/sweep_routes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>

#include "api/error.hpp"
#include "api/job_intake.hpp"
#include "api/job_json.hpp"
#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/presets.hpp"
#include "api/query.hpp"
#include "api/spec_json.hpp"
#include "api/sweep_cancel.hpp"
#include "api/sweep_order.hpp"
#include "engine/drum/spec.hpp"
#include "model/design.hpp"
#include "model/observation.hpp"
#include "quantities/input_ranges.hpp"

namespace repose::api {
namespace {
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
    using namespace quantities;
    return std::vector<BoxField>{field("rpm_lo", kRpm.lo, kRpm.hi, &B::rpm_lo),
                                 field("rpm_hi", kRpm.lo, kRpm.hi, &B::rpm_hi),
                                 field("mu_s_lo", kMuS.lo, kMuS.hi, &B::mu_s_lo),
                                 field("mu_s_hi", kMuS.lo, kMuS.hi, &B::mu_s_hi),
                                 field("mu_r_lo", kMuR.lo, kMuR.hi, &B::mu_r_lo),
                                 field("mu_r_hi", kMuR.lo, kMuR.hi, &B::mu_r_hi)};
  }();
  return fields;
}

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

// The points a sweep lists one by one ({"points":[{"mu_s","mu_r","rpm"},...]}): a design made
// elsewhere, or a study's plan posted again to resume it (docs/study.md).
std::vector<engine::FlowPoint> listed_points(const nlohmann::json& body) {
  check_keys(body, {"preset", "base", "points"});
  const auto& list = body["points"];
  if (!list.is_array() || list.empty()) {
    throw ApiError(400, "bad_request", "points must be a non-empty array of {mu_s, mu_r, rpm}",
                   "points");
  }
  if (list.size() > kMaxSweepJobs) {
    throw ApiError(422, "out_of_range",
                   "a sweep may create at most " + std::to_string(kMaxSweepJobs) + " jobs",
                   "points");
  }
  std::vector<engine::FlowPoint> points;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = "points[" + std::to_string(i) + "]";
    const auto& p = list[i];
    if (!p.is_object()) throw ApiError(400, "bad_request", where + " must be an object", where);
    check_keys(p, {"mu_s", "mu_r", "rpm"}, where + ".");
    double v[3];
    const char* names[] = {"mu_s", "mu_r", "rpm"};
    for (int k = 0; k < 3; ++k) {
      const auto it = p.find(names[k]);
      const std::string field = where + "." + names[k];
      if (it == p.end()) throw ApiError(400, "bad_request", "missing field " + field, field);
      if (!it->is_number()) throw ApiError(400, "bad_request", field + " must be a number", field);
      v[k] = it->get<double>();
    }
    points.push_back({v[0], v[1], v[2]});
  }
  return points;
}

std::vector<engine::FlowPoint> design_points(service::App& app, const nlohmann::json& body,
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
      const auto active = app.models.get(preset);
      const auto candidates = model::sobol_design(1024, box, seed);
      obs = model::adaptive_next(active->model, candidates, count, 0.34);
    } else {
      throw ApiError(422, "out_of_range", "design must be " + one_of_text(design_names()),
                     "design");
    }
  }
  std::vector<engine::FlowPoint> points;
  for (const auto& o : obs) {
    points.push_back({o.mu_s, o.mu_r, model::rpm_from_froude(o.froude, drum_diameter_m)});
  }
  return points;
}

Response post_sweep(service::App& app, const Request& request) {
  nlohmann::json body = parse_json_object(request.body);
  const bool force = take_flag(&body, force_field());
  const bool warm_start = take_flag(&body, warm_start_field());
  nlohmann::json base = nlohmann::json::object();
  if (auto it = body.find("base"); it != body.end()) {
    if (!it->is_object()) throw ApiError(400, "bad_request", "base must be an object", "base");
    base = *it;
  }
  if (body.contains("preset")) base["preset"] = body["preset"];
  if (!base.contains("preset")) throw missing_preset("preset");  // here or in base
  const std::string preset =
      base["preset"].is_string() ? base["preset"].get<std::string>() : std::string();
  // Validate the base alone first, so its errors name base fields.
  engine::DrumSpec base_spec;
  if (auto error = spec_from_json(base, &base_spec)) throw spec_error(*error, "base.");
  std::vector<engine::FlowPoint> points;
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
  } else if (body.contains("points")) {
    points = listed_points(body);
    kind = "points";
  } else if (body.contains("design")) {
    points = design_points(app, body, preset, base_spec.drum_diameter_m);
    kind = body["design"].get<std::string>();
  } else {
    throw ApiError(400, "bad_request", "a sweep needs one of grid, design or points", "grid");
  }
  // Warm: queue the points as a nearest-neighbour chain, so each can branch from one before it.
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (warm_start) order = branch_order(points);
  std::vector<storage::NewJob> jobs;
  for (std::size_t i : order) {
    nlohmann::json doc = base;
    doc["mu_s"] = points[i].mu_s;
    doc["mu_r"] = points[i].mu_r;
    doc["rpm"] = points[i].rpm;
    jobs.push_back(new_job(doc, app.max_job_particle_steps, "point " + std::to_string(i) + ": "));
    jobs.back().warm_start = warm_start;
  }
  nlohmann::json request_doc = body;
  request_doc["force"] = force;
  request_doc["warm_start"] = warm_start;
  const auto sweep = app.store.sweeps().create(kind, request_doc.dump(), jobs, force);
  if (app.hooks.job_queued) app.hooks.job_queued();
  Response r = json_response(202, {{"id", sweep.id},
                                   {"kind", sweep.kind},
                                   {"created_at", sweep.created_at},
                                   {"job_ids", sweep.job_ids}});
  r.location = "/v1/sweeps/" + std::to_string(sweep.id);
  return r;
}

// A sweep's standing: its per-status counts, overall progress and ETA (GET /v1/sweeps/{id} and
// each item of GET /v1/sweeps).
nlohmann::json sweep_standing(service::App& app, const storage::SweepRecord& sweep) {
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& [s, n] : app.store.sweeps().count_jobs_by_status(sweep.id)) {
    counts[std::string(storage::to_string(s))] = n;
  }
  // Overall progress: finished jobs count 1, running ones their own fraction. ETA: the longest
  // running job, then the queued ones at the sweep's mean run time, spread over the workers.
  const auto p = app.store.sweeps().progress(sweep.id);
  const double progress =
      p.total > 0 ? (static_cast<double>(p.finished) + p.running_progress) / p.total : 1.0;
  nlohmann::json eta = nullptr;
  if (p.queued == 0 && p.running == 0) {
    eta = 0.0;
  } else if (p.mean_job_wall_s) {
    const int workers = std::max(1, app.workers);
    eta = p.running_max_eta_s.value_or(0.0) +
          std::ceil(static_cast<double>(p.queued) / workers) * *p.mean_job_wall_s;
  } else if (p.queued == 0 && p.running_max_eta_s) {
    eta = *p.running_max_eta_s;
  }
  return {{"id", sweep.id},   {"kind", sweep.kind}, {"created_at", sweep.created_at},
          {"total", p.total}, {"counts", counts},   {"progress", progress},
          {"eta_s", eta}};
}

Response get_sweep(service::App& app, const Request& request) {
  const std::int64_t id = path_id(request);
  const auto sweep = app.store.sweeps().get(id);
  if (!sweep) throw ApiError(404, "not_found", "no sweep " + std::to_string(id), "id");
  nlohmann::json out = sweep_standing(app, *sweep);
  out["job_ids"] = sweep->job_ids;
  out["request"] = nlohmann::json::parse(sweep->request_json, nullptr, false);
  return json_response(200, out);
}

const ParamDoc& sweep_limit_param() {
  static const ParamDoc p = page_limit_param(kMaxSweepListSize, 20);
  return p;
}

Response list_sweeps(service::App& app, const Request& request) {
  check_query_params(request, {sweep_limit_param()});
  const std::int64_t limit = param_int(request, sweep_limit_param());
  nlohmann::json sweeps = nlohmann::json::array();
  for (const auto& sweep : app.store.sweeps().list_newest(limit))
    sweeps.push_back(sweep_standing(app, sweep));
  return json_response(
      200, {{"sweeps", sweeps}, {"total", app.store.sweeps().count()}, {"limit", limit}});
}

// --- the request body schema, from the fields above and the spec's field table -------------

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
  Json point = object({{"mu_s", spec["properties"]["mu_s"]},
                       {"mu_r", spec["properties"]["mu_r"]},
                       {"rpm", spec["properties"]["rpm"]}});
  Json points = array(
      point, "each point becomes a job, in this order; at most " + std::to_string(kMaxSweepJobs));
  points["minItems"] = 1;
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
        {warm_start_field().name,
         described(param_schema(warm_start_field()),
                   "every job warm-starts (see Job.warm_start), and the points are queued as a "
                   "nearest-neighbour chain so that each can branch from one before it")},
        {"grid", grid},
        {"points", points},
        {"design", one_of_strings(design_names(), "a design drawn over `box`")},
        {n_field().name, param_schema(n_field())},
        {seed_field().name, param_schema(seed_field())},
        {"box", described(fields_schema(box), "the sampled ranges (each _lo at most its _hi)")}}},
      {"additionalProperties", false},
      // The preset, at the top or in base: a sweep, like a job, never silently gets one.
      {"anyOf",
       {{{"required", {"preset"}}},
        {{"required", {"base"}},
         {"properties", {{"base", {{"type", "object"}, {"required", {"preset"}}}}}}}}},
      {"oneOf",
       {{{"required", {"grid"}},
         {"properties",
          {{"points", false}, {"design", false}, {"n", false}, {"seed", false}, {"box", false}}}},
        {{"required", {"points"}},
         {"properties",
          {{"grid", false}, {"design", false}, {"n", false}, {"seed", false}, {"box", false}}}},
        {{"required", {"design"}},
         {"properties", {{"grid", false}, {"points", false}}},
         {"allOf", {by_design}}}}}};
}

}  // namespace

void add_sweep_routes(Router& router, service::App& app) {
  service::App* c = &app;
  router.add({"POST",
              "/v1/sweeps",
              [c](const Request& r) { return post_sweep(*c, r); },
              {"Queue a sweep of jobs",
               {},
               "A grid (every combination of mu_s x mu_r x rpm), a design (paper-grid, "
               "sobol, lhs, adaptive) of n points over a box, or a list of points (a design made "
               "elsewhere, or a study's plan posted again); each job is the preset and base "
               "spec with that point. With warm_start, each job rotates on from the nearest "
               "finished warm-start flow of its branch and the points are queued as a chain. At "
               "most " +
                   std::to_string(kMaxSweepJobs) + " jobs.",
               {202, 422},
               {json_content(schema::ref("SweepCreated"))},
               {json_content(sweep_body_schema())}},
              true});
  router.add({"GET",
              "/v1/sweeps",
              [c](const Request& r) { return list_sweeps(*c, r); },
              {"The newest sweeps, newest first, each with its per-status counts, overall "
               "progress and ETA, and the number of sweeps in all",
               {sweep_limit_param()},
               "",
               {200, 422},
               {json_content(schema::ref("SweepList"))}}});
  router.add({"GET",
              "/v1/sweeps/{id}",
              [c](const Request& r) { return get_sweep(*c, r); },
              {"A sweep, its jobs, their per-status counts, overall progress and ETA",
               {},
               "",
               {200, 404},
               {json_content(schema::ref("Sweep"))}}});
  add_sweep_cancel_route(router, app);
}

}  // namespace repose::api
