// Executor: where a claimed job runs. The Dispatcher (dispatcher.hpp) owns the queue and the
// store: it claims a queued job while the executor has a free slot, submits it here, and writes
// what comes back through JobCallbacks (progress, then exactly one outcome). An executor never
// touches the store. LocalExecutor (local_executor.hpp) runs jobs on threads of this process; a
// batch-system executor would submit them elsewhere, poll, and report the same way.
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
#include <string>

#include "storage/records.hpp"

namespace repose::server {

// What a running job reports from time to time.
struct RunReport {
  storage::JobProgress progress;
  double particle_steps_per_s = 0.0;
};

// How a run ended.
struct JobOutcome {
  enum class Kind { kDone, kFailed, kCancelled };
  Kind kind = Kind::kFailed;
  storage::ResultRecord result;  // kDone
  storage::Series series;        // whatever was sampled
  std::string error;             // kFailed
};

// The dispatcher's side of one submitted job.
struct JobCallbacks {
  std::function<void(const RunReport&)> progress;  // any number of times, none after finished
  std::function<void(JobOutcome)> finished;        // exactly once per submitted job
};

class Executor {
 public:
  virtual ~Executor() = default;

  // How many jobs may be submitted and not yet finished at once (>= 1).
  virtual int capacity() const = 0;
  // Starts running `job`; called only while fewer than capacity() jobs are unfinished. A job that
  // cannot be started is finished (kFailed) rather than thrown.
  virtual void submit(const storage::JobRecord& job, JobCallbacks callbacks) = 0;
  // Asks job `id` to stop at a clean point (its outcome then is kCancelled, within ~1 s). An id
  // not submitted here, or finished, is ignored (the dispatcher repeats a cancel that came while
  // the job was being submitted).
  virtual void cancel(std::int64_t id) = 0;
  // Asks every unfinished job to stop as cancel() does and returns once each one's finished() has
  // returned; no callback runs afterwards. Idempotent.
  virtual void stop() = 0;
};

// How log lines name a job: "job 3 (tiny)".
inline std::string job_label(const storage::JobRecord& job) {
  return "job " + std::to_string(job.id) + " (" + job.preset + ")";
}

}  // namespace repose::server
