// The sweep use cases: the points a sweep runs (a grid, a design drawn over a box, or points
// listed one by one), the order they are queued in, queueing all its jobs at once, where a
// sweep's jobs stand (per-status counts, overall progress, ETA), and cancelling them. Each job
// of a sweep is checked as one job is (service/jobs.hpp) before anything is queued. Thread-safe
// as the App's store and hooks are.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/drum/flow_state.hpp"
#include "model/design.hpp"
#include "service/app.hpp"
#include "service/jobs.hpp"
#include "storage/records.hpp"

namespace repose::service {

using storage::SweepRecord;

// Most jobs one sweep may create.
inline constexpr std::int64_t kMaxSweepJobs = 2000;

// Refuses (kOutOfRange naming `field`) a sweep of more than kMaxSweepJobs jobs.
void check_sweep_size(double jobs, const std::string& field);

// Every combination of the values, rpm outermost, then mu_s, then mu_r (field "grid").
std::vector<engine::FlowPoint> grid_points(const std::vector<double>& mu_s,
                                           const std::vector<double>& mu_r,
                                           const std::vector<double>& rpm);

// The designs a sweep may draw: paper-grid (the paper's 320 points), sobol, lhs and adaptive
// (the points the preset's current model knows least about, from 1024 Sobol candidates).
const std::vector<std::string>& design_kinds();
// Refuses (kOutOfRange, field "box") a box with a _lo above its _hi.
void check_box(const model::DesignBox& box);
// The n points (not for paper-grid) of design `kind` over `box`; kOutOfRange for an unknown kind.
std::vector<engine::FlowPoint> design_points(App& app, const std::string& kind, std::size_t n,
                                             std::uint64_t seed, const model::DesignBox& box,
                                             const std::string& preset);

// The order the points are queued in: as given, or with warm_start a nearest-neighbour chain
// (service/sweep_order.hpp) so that each job can branch from one before it.
std::vector<std::size_t> queue_order(const std::vector<engine::FlowPoint>& points, bool warm_start);

// Creates the sweep and queues its jobs in one transaction (identical specs reused unless
// `force`), then wakes the workers.
SweepRecord create_sweep(App& app, const std::string& kind, const std::string& request_json,
                         const std::vector<NewJob>& jobs, bool force);
// As create_sweep, with an idempotency key (as submit_job's): the key's sweep again when it came
// with the same request (replayed), kKeyReused when with another.
struct SweepCreated {
  SweepRecord sweep;
  bool replayed = false;
};
SweepCreated create_sweep(App& app, const std::string& kind, const std::string& request_json,
                          const std::vector<NewJob>& jobs, bool force,
                          const IdempotencyKey* key);

// Where a sweep's jobs stand. progress: finished jobs count 1, running ones their own fraction.
// eta_s: the longest running job, then the queued ones at the sweep's mean run time spread over
// the App's workers; none while no run of the sweep has finished (unless nothing is queued).
struct SweepStanding {
  SweepRecord sweep;
  std::map<JobStatus, std::int64_t> counts;
  std::int64_t total = 0;
  double progress = 0.0;
  std::optional<double> eta_s;
};
SweepStanding sweep_standing(App& app, const SweepRecord& sweep);
// Sweep `id` (with its job ids) and its standing; kNotFound when there is none.
SweepStanding get_sweep(App& app, std::int64_t id);
// The newest `limit` sweeps, newest first, each with its standing, and how many there are.
struct SweepList {
  std::vector<SweepStanding> sweeps;
  std::int64_t total = 0;
};
SweepList list_sweeps(App& app, std::int64_t limit);

// Cancels each of sweep `id`'s jobs as cancel_job would; kNotFound when there is no such sweep.
struct SweepCancelled {
  std::int64_t cancelled = 0;                // queued jobs cancelled at once
  std::int64_t stopping = 0;                 // running jobs asked to stop
  std::int64_t finished = 0;                 // jobs already finished, left alone
  std::map<JobStatus, std::int64_t> counts;  // the sweep's jobs per status afterwards
};
SweepCancelled cancel_sweep(App& app, std::int64_t id);

}  // namespace repose::service
