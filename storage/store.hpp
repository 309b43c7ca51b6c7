// Store: the service's durable state in one SQLite file (WAL mode, schema migrated on open).
// Every write is one transaction; a call returns after its commit. Thread-safe: calls are
// serialised on one connection (each is a few SQLite statements, well under a millisecond).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "storage/records.hpp"
#include "storage/sqlite.hpp"

namespace repose::storage {

class Store {
 public:
  // Opens or creates the file (its folder must exist) and applies missing migrations.
  explicit Store(const std::string& path);

  int schema_version() const { return schema_version_; }
  // Caps the file at about `bytes` (PRAGMA max_page_count; never below its current size); 0
  // lifts the cap. A write past it fails with SQLITE_FULL, exactly as on a full disk.
  void set_size_limit(std::int64_t bytes);
  const std::string& path() const { return path_; }

  // --- jobs -----------------------------------------------------------------------------------
  struct Inserted {
    JobRecord job;
    bool created = false;  // false: an identical spec (same hash) already had this job
  };
  // Queues a job, unless force is false and a job with the same spec hash exists (any status
  // but failed/cancelled), which is returned instead.
  Inserted insert_job(const NewJob& job, bool force);
  std::optional<JobRecord> get_job(std::int64_t id);
  // Newest first; status filter optional.
  std::vector<JobRecord> list_jobs(std::optional<JobStatus> status, std::int64_t limit,
                                   std::int64_t offset);
  std::map<JobStatus, std::int64_t> count_jobs_by_status();

  // Atomically moves the oldest queued job to running and returns it.
  std::optional<JobRecord> claim_next_job();
  void update_progress(std::int64_t id, const JobProgress& progress);
  bool cancel_requested(std::int64_t id);
  // running -> done, with its result and series, in one transaction; returns the result id.
  std::int64_t complete_job(std::int64_t id, ResultRecord result, const Series& series);
  // running -> failed (with the reason) or cancelled; a partial series is kept when given.
  void fail_job(std::int64_t id, const std::string& reason, const Series& series);
  void mark_cancelled(std::int64_t id, const Series& series);
  // running -> queued without counting an attempt (graceful shutdown).
  void requeue_job(std::int64_t id);

  enum class CancelOutcome { kNotFound, kCancelled, kRequested, kAlreadyFinished };
  // queued -> cancelled at once; running -> cancel_requested (the worker stops it).
  CancelOutcome request_cancel(std::int64_t id);

  struct Recovery {
    std::int64_t requeued = 0;
    std::int64_t failed = 0;
  };
  // On start: jobs left running by a crash are queued again with attempts + 1; a job reaching
  // max_attempts is failed with the reason.
  Recovery recover_interrupted(int max_attempts = 3);

  Series get_series(std::int64_t job_id);

  // --- results --------------------------------------------------------------------------------
  std::int64_t insert_result(ResultRecord result);  // imported results (job_id empty)
  std::vector<std::int64_t> insert_results(const std::vector<ResultRecord>& results);  // one txn
  std::optional<ResultRecord> result_for_job(std::int64_t job_id);
  // Oldest first; preset filter optional (empty string: all).
  std::vector<ResultRecord> list_results(const std::string& preset, std::int64_t limit,
                                         std::int64_t offset);
  std::int64_t count_results(const std::string& preset);

  // --- model versions -------------------------------------------------------------------------
  std::int64_t insert_model_version(ModelVersionRecord record);
  std::vector<ModelVersionRecord> list_model_versions(const std::string& preset);
  std::optional<ModelVersionRecord> latest_model_version(const std::string& preset);
  std::optional<ModelVersionRecord> get_model_version(std::int64_t id);

  // --- sweeps ---------------------------------------------------------------------------------
  // Creates the sweep and all its jobs in one transaction (identical specs de-duplicated as in
  // insert_job unless force).
  SweepRecord create_sweep(const std::string& kind, const std::string& request_json,
                           const std::vector<NewJob>& jobs, bool force);
  std::optional<SweepRecord> get_sweep(std::int64_t id);
  std::map<JobStatus, std::int64_t> count_sweep_jobs_by_status(std::int64_t sweep_id);
  // Where a sweep's jobs stand, for its overall progress and ETA.
  struct SweepProgress {
    std::int64_t total = 0, finished = 0, queued = 0, running = 0;
    double running_progress = 0.0;            // sum of the running jobs' progress (0..1 each)
    std::optional<double> running_max_eta_s;  // the longest ETA among running jobs
    std::optional<double> mean_job_wall_s;    // mean wall time of the sweep's finished runs
  };
  SweepProgress sweep_progress(std::int64_t sweep_id);

  // --- measurements ---------------------------------------------------------------------------
  std::int64_t insert_measurement(MeasurementRecord record);
  std::vector<MeasurementRecord> list_measurements(const std::string& material);

 private:
  Inserted insert_job_locked(const NewJob& job, bool force);
  std::int64_t insert_result_locked(const ResultRecord& result);
  std::optional<JobRecord> get_job_locked(std::int64_t id);
  void write_series_locked(std::int64_t job_id, const Series& series);

  std::string path_;
  std::mutex mutex_;
  std::unique_ptr<Connection> db_;
  int schema_version_ = 0;
};

}  // namespace repose::storage
