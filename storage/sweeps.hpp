// Sweeps: a named group of jobs posted together (a grid, a Sobol or an adaptive design), with
// where its jobs stand for an overall progress and ETA. The jobs themselves live in the JobQueue.
// Thread-safe: writes take the Database write lock, reads a reading connection.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "storage/database.hpp"
#include "storage/idempotency.hpp"
#include "storage/records.hpp"

namespace repose::storage {

class Sweeps {
 public:
  explicit Sweeps(Database& db) : db_(db) {}

  // Creates the sweep and queues all its jobs in one transaction (identical specs de-duplicated
  // as in JobQueue::insert unless force).
  SweepRecord create(const std::string& kind, const std::string& request_json,
                     const std::vector<NewJob>& jobs, bool force);
  // As create, with an idempotency key checked and remembered in the same transaction: a key
  // seen with the same request answers with its sweep again (key kSame), one seen with another
  // request creates nothing (kOther, sweep empty).
  struct Created {
    SweepRecord sweep;
    KeyMatch key = KeyMatch::kNew;
  };
  Created create(const std::string& kind, const std::string& request_json,
                 const std::vector<NewJob>& jobs, bool force, const IdempotencyKey* key);
  std::optional<SweepRecord> get(std::int64_t id);
  // The newest `limit` sweeps, newest first, without their job_ids (get() reads those).
  std::vector<SweepRecord> list_newest(std::int64_t limit);
  std::int64_t count();
  std::map<JobStatus, std::int64_t> count_jobs_by_status(std::int64_t sweep_id);

  // Where a sweep's jobs stand, for its overall progress and ETA.
  struct Progress {
    std::int64_t total = 0, finished = 0, queued = 0, running = 0;
    double running_progress = 0.0;            // sum of the running jobs' progress (0..1 each)
    std::optional<double> running_max_eta_s;  // the longest ETA among running jobs
    std::optional<double> mean_job_wall_s;    // mean wall time of the sweep's finished runs
  };
  Progress progress(std::int64_t sweep_id);

 private:
  Database& db_;
};

}  // namespace repose::storage
