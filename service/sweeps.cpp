#include "service/sweeps.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "model/observation.hpp"
#include "service/error.hpp"
#include "service/sweep_order.hpp"

namespace repose::service {

void check_sweep_size(double jobs, const std::string& field) {
  if (jobs <= static_cast<double>(kMaxSweepJobs)) return;
  throw Error(ErrorKind::kOutOfRange,
              "a sweep may create at most " + std::to_string(kMaxSweepJobs) + " jobs", field);
}

std::vector<engine::FlowPoint> grid_points(const std::vector<double>& mu_s,
                                           const std::vector<double>& mu_r,
                                           const std::vector<double>& rpm) {
  check_sweep_size(static_cast<double>(mu_s.size()) * mu_r.size() * rpm.size(), "grid");
  std::vector<engine::FlowPoint> points;
  for (double r : rpm)
    for (double s : mu_s)
      for (double m : mu_r) points.push_back({s, m, r});
  return points;
}

const std::vector<std::string>& design_kinds() {
  static const std::vector<std::string> names = {"paper-grid", "sobol", "lhs", "adaptive"};
  return names;
}

void check_box(const model::DesignBox& box) {
  if (box.rpm_lo > box.rpm_hi || box.mu_s_lo > box.mu_s_hi || box.mu_r_lo > box.mu_r_hi)
    throw Error(ErrorKind::kOutOfRange, "box: every _lo must not exceed its _hi", "box");
}

std::vector<engine::FlowPoint> design_points(App& app, const std::string& kind, std::size_t n,
                                             std::uint64_t seed, const model::DesignBox& box,
                                             const std::string& preset) {
  std::vector<model::Observation> obs;
  if (kind == "paper-grid") {
    obs = model::paper_grid(box.drum_diameter_m);
  } else if (kind == "sobol") {
    obs = model::sobol_design(n, box, seed);
  } else if (kind == "lhs") {
    obs = model::latin_hypercube(n, box, seed);
  } else if (kind == "adaptive") {
    const auto active = app.models.get(preset);
    const auto candidates = model::sobol_design(1024, box, seed);
    obs = model::adaptive_next(active->model, candidates, n, 0.34);
  } else {
    std::string names;
    for (const auto& k : design_kinds()) names += (names.empty() ? "" : ", ") + k;
    throw Error(ErrorKind::kOutOfRange, "design must be one of " + names, "design");
  }
  std::vector<engine::FlowPoint> points;
  for (const auto& o : obs) {
    points.push_back({o.mu_s, o.mu_r, model::rpm_from_froude(o.froude, box.drum_diameter_m)});
  }
  return points;
}

std::vector<std::size_t> queue_order(const std::vector<engine::FlowPoint>& points,
                                     bool warm_start) {
  if (warm_start) return branch_order(points);
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  return order;
}

SweepRecord create_sweep(App& app, const std::string& kind, const std::string& request_json,
                         const std::vector<NewJob>& jobs, bool force) {
  return create_sweep(app, kind, request_json, jobs, force, nullptr).sweep;
}

SweepCreated create_sweep(App& app, const std::string& kind, const std::string& request_json,
                          const std::vector<NewJob>& jobs, bool force,
                          const IdempotencyKey* key) {
  const auto created = app.store.sweeps().create(kind, request_json, jobs, force, key);
  if (created.key == storage::KeyMatch::kOther) throw key_reused(*key);
  const bool replayed = created.key == storage::KeyMatch::kSame;
  if (!replayed && app.hooks.job_queued) app.hooks.job_queued();
  return {created.sweep, replayed};
}

SweepStanding sweep_standing(App& app, const SweepRecord& sweep) {
  SweepStanding s{sweep, app.store.sweeps().count_jobs_by_status(sweep.id), 0, 0.0, std::nullopt};
  const auto p = app.store.sweeps().progress(sweep.id);
  s.total = p.total;
  s.progress = p.total > 0 ? (static_cast<double>(p.finished) + p.running_progress) / p.total : 1.0;
  if (p.queued == 0 && p.running == 0) {
    s.eta_s = 0.0;
  } else if (p.mean_job_wall_s) {
    const int workers = std::max(1, app.workers);
    s.eta_s = p.running_max_eta_s.value_or(0.0) +
              std::ceil(static_cast<double>(p.queued) / workers) * *p.mean_job_wall_s;
  } else if (p.queued == 0 && p.running_max_eta_s) {
    s.eta_s = *p.running_max_eta_s;
  }
  return s;
}

namespace {

SweepRecord existing_sweep(App& app, std::int64_t id) {
  auto sweep = app.store.sweeps().get(id);
  if (!sweep) throw Error(ErrorKind::kNotFound, "no sweep " + std::to_string(id), "id");
  return *sweep;
}

}  // namespace

SweepStanding get_sweep(App& app, std::int64_t id) {
  return sweep_standing(app, existing_sweep(app, id));
}

SweepList list_sweeps(App& app, std::int64_t limit) {
  SweepList list;
  for (const auto& sweep : app.store.sweeps().list_newest(limit))
    list.sweeps.push_back(sweep_standing(app, sweep));
  list.total = app.store.sweeps().count();
  return list;
}

SweepCancelled cancel_sweep(App& app, std::int64_t id) {
  const SweepRecord sweep = existing_sweep(app, id);
  SweepCancelled out;
  for (const std::int64_t job : sweep.job_ids) {
    switch (app.store.jobs().request_cancel(job)) {
      case storage::JobQueue::CancelOutcome::kCancelled:
        ++out.cancelled;
        break;
      case storage::JobQueue::CancelOutcome::kRequested:
        ++out.stopping;
        if (app.hooks.cancel_running) app.hooks.cancel_running(job);
        break;
      case storage::JobQueue::CancelOutcome::kAlreadyFinished:
      case storage::JobQueue::CancelOutcome::kNotFound:
        ++out.finished;
        break;
    }
  }
  out.counts = app.store.sweeps().count_jobs_by_status(id);
  return out;
}

}  // namespace repose::service
