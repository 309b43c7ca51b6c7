// JobQueue: the simulation jobs, their status machine and their AoR series. A job is queued,
// claimed by one executor (running), and ends done (with its result, in the same transaction),
// failed or cancelled; a running job can also go back to queued (graceful stop, crash recovery).
// Every status change is one row of the transition table in job_table.cpp; a change a job's
// current status does not allow leaves the row untouched.
// Thread-safe: writes take the Database write lock, reads a reading connection; claim_next()
// hands each queued job to exactly one caller.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "storage/database.hpp"
#include "storage/idempotency.hpp"
#include "storage/records.hpp"

namespace repose::storage {

class JobQueue {
 public:
  explicit JobQueue(Database& db) : db_(db) {}

  // Called with a job's id (on the writing thread, after the commit) whenever it ends: done,
  // failed or cancelled. Set before the queue is shared; the long-poll of GET /v1/jobs/{id}.
  void set_on_finished(std::function<void(std::int64_t)> f) { on_finished_ = std::move(f); }

  struct Inserted {
    JobRecord job;
    bool created = false;  // false: an identical spec (same hash) already had this job
    KeyMatch key = KeyMatch::kNew;  // kSame: the key's job, again; kOther: nothing done
  };
  // Queues a job, unless force is false and a job of the same identity exists, which is returned
  // instead: the same spec hash and the same warm_start, not failed or cancelled, and no cancel
  // requested (a dying job is not an answer). With `key`, in the same transaction: a key seen
  // with the same request answers with its job again, one seen with another request does nothing.
  Inserted insert(const NewJob& job, bool force, const IdempotencyKey* key = nullptr);
  std::optional<JobRecord> get(std::int64_t id);
  // Newest first; status filter optional (job_listing.cpp).
  std::vector<JobRecord> list(std::optional<JobStatus> status, std::int64_t limit,
                              std::int64_t offset);
  std::vector<JobRecord> list(const JobQuery& query);
  // The jobs matching query's status and label (not its cursor or page).
  std::int64_t count(const JobQuery& query);
  std::map<JobStatus, std::int64_t> count_by_status();

  // Atomically moves the oldest queued job to running and returns it.
  std::optional<JobRecord> claim_next();
  // Running jobs only. With so_far, the job's series is replaced by it (in the same transaction),
  // so that it can be read while the job runs.
  void update_progress(std::int64_t id, const JobProgress& progress,
                       const Series* so_far = nullptr);
  // Records where a running job runs outside this process (its Slurm job id).
  void set_executor_ref(std::int64_t id, const std::string& ref);
  // Sets a running job's phase alone ("pending" while its executor holds it for resources).
  void set_phase(std::int64_t id, const std::string& phase);
  bool cancel_requested(std::int64_t id);
  // running -> done, with its result and series, in one transaction; returns the result id.
  std::int64_t complete(std::int64_t id, ResultRecord result, const Series& series);
  // running -> failed (with the reason) or cancelled; a partial series is kept when given.
  void fail(std::int64_t id, const std::string& reason, const Series& series);
  void mark_cancelled(std::int64_t id, const Series& series);
  // running -> queued without counting an attempt (graceful shutdown).
  void requeue(std::int64_t id);
  // A run lost by its executor (a batch job that failed, timed out, ran out of memory, lost its
  // node or was cancelled outside Repose): running -> queued with attempts + 1 and the reason in
  // `error`, or -> failed with the reason when that makes max_attempts. True when queued again.
  bool retry_or_fail(std::int64_t id, const std::string& reason, int max_attempts,
                     const Series& series);

  enum class CancelOutcome { kNotFound, kCancelled, kRequested, kAlreadyFinished };
  // queued -> cancelled at once; running -> cancel_requested (its executor stops it).
  CancelOutcome request_cancel(std::int64_t id);

  struct Recovery {
    std::int64_t requeued = 0;
    std::int64_t failed = 0;
    std::int64_t kept = 0;  // placed jobs left running for their executor to re-attach
  };
  // On start: jobs left running by a crash are queued again with attempts + 1; a job reaching
  // max_attempts is failed with the reason; one whose cancel was requested is cancelled. With
  // keep_placed, jobs with an executor_ref (still running in a batch system) are left running.
  Recovery recover_interrupted(int max_attempts = 3, bool keep_placed = false);
  // Running jobs with an executor_ref, oldest first.
  std::vector<JobRecord> running_placed();

  Series series(std::int64_t job_id);

  // A finished run restored from an export (POST /v1/results/import of rows with their identity):
  // the job as it was posted and the result it gave; without a job, a plain imported result.
  struct Restored {
    std::optional<NewJob> job;
    ResultRecord result;
  };
  // Stores all in one transaction: each with a job as a done job with its result, unless a job of
  // the same identity (see insert) exists, when the row is skipped; each without as a result.
  // Returns the new result id of each, or nullopt for a skipped one. Restoring the same export
  // twice stores none of its identified rows the second time.
  std::vector<std::optional<std::int64_t>> restore_done(const std::vector<Restored>& runs);

 private:
  void finished(std::int64_t id) const;

  Database& db_;
  std::function<void(std::int64_t)> on_finished_;
};

// Queues one job (see JobQueue::insert) on a connection whose lock and transaction the caller
// holds: for a sweep, which creates all its jobs in one transaction.
JobQueue::Inserted insert_job_row(Connection& db, const NewJob& job, bool force);

}  // namespace repose::storage
