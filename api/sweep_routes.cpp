#include "api/sweep_routes.hpp"

#include <set>

#include "api/error.hpp"
#include "api/job_intake.hpp"
#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/presets.hpp"
#include "api/query.hpp"
#include "api/spec_schema.hpp"
#include "api/sweep_cancel.hpp"
#include "api/sweep_fields.hpp"
#include "engine/drum/spec.hpp"
#include "service/job_intake.hpp"
#include "service/sweeps.hpp"

namespace repose::api {
namespace {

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
  service::check_sweep_size(static_cast<double>(list.size()), "points");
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

// The design a sweep draws: its box (each bound in its range, each _lo at most its _hi), n and
// seed.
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
    service::check_box(box);
  }
  std::size_t n = 0;
  std::uint64_t seed = 0;
  if (kind != "paper-grid") {
    const auto count = json_optional_int(body, sweep_n_field());
    if (!count) throw ApiError(400, "bad_request", "missing field n", "n");
    n = static_cast<std::size_t>(*count);
    seed = static_cast<std::uint64_t>(json_optional_int(body, sweep_seed_field())
                                          .value_or(sweep_seed_field().fallback.get<int>()));
  }
  return service::design_points(app, kind, n, seed, box, preset);
}

Response post_sweep(service::App& app, const Request& request) {
  nlohmann::json body = parse_json_object(request.body);
  const auto key = idempotency_key(request, "sweeps", body);
  const bool force = take_flag(&body, force_field());
  const bool warm_start = take_flag(&body, warm_start_field());
  const std::string label = take_label(&body);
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
  if (auto error = spec::spec_from_json(base, &base_spec)) throw service::spec_refusal(*error, "base.");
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
    points = service::grid_points(ms, mr, rp);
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
  std::vector<service::NewJob> jobs;
  for (std::size_t i : service::queue_order(points, warm_start)) {
    nlohmann::json doc = base;
    doc["mu_s"] = points[i].mu_s;
    doc["mu_r"] = points[i].mu_r;
    doc["rpm"] = points[i].rpm;
    jobs.push_back(service::new_job(doc, app.max_job_particle_steps, "point " + std::to_string(i) + ": "));
    jobs.back().warm_start = warm_start;
    jobs.back().label = label;
  }
  nlohmann::json request_doc = body;
  request_doc["force"] = force;
  request_doc["warm_start"] = warm_start;
  if (!label.empty()) request_doc["label"] = label;
  const auto created = service::create_sweep(app, kind, request_doc.dump(), jobs, force,
                                             key ? &*key : nullptr);
  const service::SweepRecord& sweep = created.sweep;
  nlohmann::json out = {{"id", sweep.id},
                        {"kind", sweep.kind},
                        {"created_at", sweep.created_at},
                        {"job_ids", sweep.job_ids}};
  if (key) out["replayed"] = created.replayed;
  Response r = json_response(created.replayed ? 200 : 202, out);
  r.location = "/v1/sweeps/" + std::to_string(sweep.id);
  return r;
}

// A sweep's standing as GET /v1/sweeps/{id} and each item of GET /v1/sweeps answer it.
nlohmann::json standing_json(const service::SweepStanding& s) {
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& [status, n] : s.counts) counts[std::string(names::name_of(status))] = n;
  nlohmann::json eta = nullptr;
  if (s.eta_s) eta = *s.eta_s;
  return {{"id", s.sweep.id}, {"kind", s.sweep.kind}, {"created_at", s.sweep.created_at},
          {"total", s.total}, {"counts", counts},     {"progress", s.progress},
          {"eta_s", eta}};
}

Response get_sweep(service::App& app, const Request& request) {
  const service::SweepStanding s = service::get_sweep(app, path_id(request));
  nlohmann::json out = standing_json(s);
  out["job_ids"] = s.sweep.job_ids;
  out["request"] = nlohmann::json::parse(s.sweep.request_json, nullptr, false);
  return json_response(200, out);
}

const ParamDoc& sweep_limit_param() {
  static const ParamDoc p = page_limit_param(kMaxSweepListSize, 20);
  return p;
}

Response list_sweeps(service::App& app, const Request& request) {
  check_query_params(request, {sweep_limit_param()});
  const std::int64_t limit = param_int(request, sweep_limit_param());
  const service::SweepList list = service::list_sweeps(app, limit);
  nlohmann::json sweeps = nlohmann::json::array();
  for (const auto& s : list.sweeps) sweeps.push_back(standing_json(s));
  return json_response(200, {{"sweeps", sweeps}, {"total", list.total}, {"limit", limit}});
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
                   std::to_string(kMaxSweepJobs) + " jobs. A label is given to each of its "
                   "jobs (GET /v1/jobs?label=). " + idempotency_key_doc(),
               {200, 202, 422},
               {json_content(schema::ref("SweepCreated"))},
               {json_content(sweep_body_schema())},
               {idempotency_key_header()}},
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
