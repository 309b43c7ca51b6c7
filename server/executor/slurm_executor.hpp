// SlurmExecutor: the `slurm` Executor. Each submitted job becomes one Slurm batch job (sbatch)
// that runs `repose run spec.json --out DIR` in its own directory under the work directory, a
// filesystem the daemon shares with the compute nodes (slurm_batch_job.hpp writes its files):
//   WORKDIR/job-<id>/attempt-<n>/{spec.json, job.sh, slurm-<slurm id>.out, progress.json,
//                                 series.csv, result.json}      (run_dir.hpp has the formats)
// One poll thread follows every unfinished job: it reports progress.json (and the series so far)
// when it changes, lists the user's jobs with squeue, and concludes a job Slurm no longer lists
// (or lists in a final state) from its result.json and its final state (scontrol, else sacct;
// slurm_outcome.hpp): done; failed (the run itself failed); cancelled (through cancel()); lost
// otherwise (failed, timed out, out of memory, node lost, or cancelled outside Repose: the
// dispatcher runs it again up to its attempts limit). stop() leaves the Slurm jobs running and
// finishes them kDetached; attach() follows them again after a restart. A job an earlier daemon
// submitted but did not record (killed between sbatch and the write) is found by its name,
// repose-job-<id>, and adopted instead of submitted twice.
//
// Thread-safety: as Executor says. mutex_ guards tracked_, stopping_ and the counters; wake_
// signals a cancel or stop() to the poll thread. Callbacks run on the poll thread (and on the
// claim thread inside submit() when sbatch fails), never under mutex_.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "server/executor/executor.hpp"
#include "server/executor/slurm_batch_job.hpp"
#include "server/executor/slurm_client.hpp"

namespace repose::server {

class SlurmExecutor final : public Executor {
 public:
  // Creates the work directory (throws std::runtime_error when it cannot) and starts polling.
  SlurmExecutor(SlurmConfig config, SlurmClient client = SlurmClient());
  ~SlurmExecutor() override;

  int capacity() const override { return config_.max_jobs; }
  void submit(const storage::JobRecord& job, JobCallbacks callbacks) override;
  bool attach(const storage::JobRecord& job, JobCallbacks callbacks) override;
  void cancel(std::int64_t id) override;
  void stop() override;
  ExecutorStatus status() const override;

 private:
  struct Tracked {
    storage::JobRecord job;
    JobCallbacks callbacks;
    std::string slurm_id;
    std::string dir;
    bool cancel_requested = false;  // through cancel(): a CANCELLED end is then kCancelled
    bool cancel_sent = false;
    std::string state = "PENDING";  // as squeue last listed it
    std::string last_progress;      // progress.json as last reported
    bool waiting = false;           // as last told through callbacks.waiting (poller only)
  };

  void track(const storage::JobRecord& job, JobCallbacks callbacks, const std::string& slurm_id,
             const std::string& dir);
  void poll_loop();
  void poll_once();
  void report_progress(Tracked& t);
  // Tells the dispatcher when Slurm starts holding the job for resources, or stops.
  void report_waiting(Tracked& t, bool waiting);

  const SlurmConfig config_;
  const SlurmClient client_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::int64_t submitted_ = 0;
  std::map<std::int64_t, std::shared_ptr<Tracked>> tracked_;  // unfinished, by Repose job id
  std::thread poller_;
};

}  // namespace repose::server
