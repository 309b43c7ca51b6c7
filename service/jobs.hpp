// The job queue's use cases: queue a job once its worst-case cost is within the server's limit,
// read jobs with their results, AoR series and latest particle state, and cancel one (queued:
// at once; running: the daemon is asked to stop it). The records are the store's, re-exported
// here for the adapters. Thread-safe as the App's store and hooks are.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/drum/spec.hpp"
#include "service/app.hpp"
#include "service/error.hpp"
#include "storage/records.hpp"

namespace repose::service {

using storage::IdempotencyKey;  // a client's key of a post, and the request it came with
using storage::JobQuery;        // which jobs a listing wants (status, label, page or cursor)
using storage::JobRecord;
using storage::JobSnapshot;
using storage::JobStatus;
using storage::NewJob;  // a job to queue: its request, resolved spec, spec hash and preset
using storage::ResultRecord;
using storage::Series;

// Refuses (kTooCostly, field where + "duration_s") a spec whose worst-case cost
// (engine::max_particle_steps) exceeds max_particle_steps; `where` prefixes the message too.
void check_cost(const engine::DrumSpec& spec, double max_particle_steps,
                const std::string& where = {});

// Queues `job`, or finds the identical one posted before (unless `force`); wakes the workers
// when a job was created. With `key`: a key seen (in the kept 24 h) with the same request answers
// with its job again (replayed), one seen with another request is refused (kKeyReused).
struct Submitted {
  JobRecord job;
  bool created = false;
  bool replayed = false;
};
Submitted submit_job(App& app, const NewJob& job, bool force,
                     const IdempotencyKey* key = nullptr);

// The refusal of a key seen with another request (kKeyReused, field "Idempotency-Key").
Error key_reused(const IdempotencyKey& key);

// A job with its result once done.
struct JobView {
  JobRecord job;
  std::optional<ResultRecord> result;
};
std::optional<JobView> find_job(App& app, std::int64_t id);

// One page of jobs, newest first (only `status` when given), and how many there are in all.
// next_before_id: the cursor of the next page (the last job's id), none when this one is the last.
struct JobPage {
  std::vector<JobView> jobs;
  std::int64_t total = 0;
  std::optional<std::int64_t> next_before_id;
};
JobPage list_jobs(App& app, const JobQuery& query);
JobPage list_jobs(App& app, std::optional<JobStatus> status, std::int64_t limit,
                  std::int64_t offset);

Series job_series(App& app, std::int64_t id);
std::optional<JobSnapshot> job_snapshot(App& app, std::int64_t id);

// Cancels job `id`: a queued one at once, a running one is asked to stop (stopping = true).
// kNotFound when there is no such job, kConflict when it has already finished.
struct Cancelled {
  JobRecord job;  // as it stands afterwards
  bool stopping = false;
};
Cancelled cancel_job(App& app, std::int64_t id);

}  // namespace repose::service
