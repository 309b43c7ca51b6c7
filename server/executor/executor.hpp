// Executor: where a claimed job runs. The Dispatcher (dispatcher.hpp) owns the queue and the
// store: it claims a queued job while the executor has a free slot, submits it here, and writes
// what comes back through JobCallbacks (where it was placed, progress, then exactly one outcome).
// An executor never touches the store. LocalExecutor (local_executor.hpp) runs jobs on threads of
// this process; SlurmExecutor (slurm_executor.hpp) submits them to a Slurm cluster, polls, and
// reports the same way.
//
// Thread-safety: submit(), cancel() and stop() are called by the dispatcher, submit() only from its
// claim thread and never after stop() has begun; cancel() from any thread (an HTTP request).
// capacity() is read once, before the first submit(). The callbacks may be called from any thread
// the executor chooses (also from inside submit()), but not while holding a lock that submit(),
// cancel() or stop() take: finished() blocks while the outcome is recorded (retried while the
// store refuses writes, up to about a minute).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "service/executor_status.hpp"
#include "storage/records.hpp"

namespace repose::server {

// What a running job reports from time to time.
struct RunReport {
  storage::JobProgress progress;
  double particle_steps_per_s = 0.0;
  std::optional<storage::Series> series_so_far;  // the AoR series sampled so far, when known
  // The particles, about once a second of simulated time (local runs only).
  std::optional<storage::JobSnapshot> snapshot;
};

// How a run ended.
//   kDone, kFailed, kCancelled: final (kFailed: the run itself failed, retrying cannot help).
//   kLost: the run was lost where it ran (a batch job failed, timed out, ran out of memory, lost
//          its node, or was cancelled there without a cancel request); it is run again up to the
//          attempts limit, then failed with `error`.
//   kDetached: the executor stopped following a job that goes on running elsewhere; the job stays
//          running, and the next start re-attaches to it (Executor::attach).
struct JobOutcome {
  enum class Kind { kDone, kFailed, kCancelled, kLost, kDetached };
  Kind kind = Kind::kFailed;
  storage::ResultRecord result;  // kDone
  storage::Series series;        // whatever was sampled
  std::string error;             // kFailed, kLost
  std::optional<storage::JobSnapshot> snapshot;  // the particles at the end, when known
};

// The dispatcher's side of one submitted job.
struct JobCallbacks {
  std::function<void(const std::string& ref)> placed;  // where it runs (a Slurm job id); optional
  std::function<void(const RunReport&)> progress;      // any number of times, none after finished
  std::function<void(JobOutcome)> finished;            // exactly once per submitted job
  // True when the executor starts holding the job for resources (Slurm PENDING), false when it
  // starts it (before its run has reported); optional.
  std::function<void(bool waiting)> waiting;
};

using service::ExecutorStatus;

class Executor {
 public:
  virtual ~Executor() = default;

  // How many jobs may be submitted and not yet finished at once (>= 1).
  virtual int capacity() const = 0;
  // Starts running `job`; called only while fewer than capacity() jobs are unfinished. A job that
  // cannot be started is finished (kFailed) rather than thrown.
  virtual void submit(const storage::JobRecord& job, JobCallbacks callbacks) = 0;
  // Follows a job placed by an earlier process (job.executor_ref set), as if submitted now;
  // counts against capacity(). False when this executor cannot (the job is then run again).
  virtual bool attach(const storage::JobRecord& /*job*/, JobCallbacks /*callbacks*/) {
    return false;
  }
  // Asks job `id` to stop at a clean point (its outcome then is kCancelled, within ~1 s). An id
  // not submitted here, or finished, is ignored (the dispatcher repeats a cancel that came while
  // the job was being submitted).
  virtual void cancel(std::int64_t id) = 0;
  // Asks every unfinished job to stop as cancel() does and returns once each one's finished() has
  // returned; no callback runs afterwards. Idempotent. (An executor whose jobs run outside
  // this process may instead finish them kDetached and leave them running.)
  virtual void stop() = 0;
  virtual ExecutorStatus status() const = 0;
};

// How log lines name a job: "job 3 (tiny)".
inline std::string job_label(const storage::JobRecord& job) {
  return "job " + std::to_string(job.id) + " (" + job.preset + ")";
}

}  // namespace repose::server
