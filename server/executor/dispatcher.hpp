// Dispatcher: the job queue's side of running jobs, the same for every Executor. One thread
// claims queued jobs (transactionally) while the executor has a free slot and submits them; what
// the executor reports is written back: progress, particle snapshots, and the outcome - done
// (result + series in one transaction), failed (with the reason), cancelled, lost (run again up
// to kMaxAttempts, then failed), detached (left running where it runs), or, when the dispatcher
// is stopping, back to queued. A write the store refuses (disk full) is retried; a job is never
// left `running` while the store accepts any write, unless it runs elsewhere (placed, with an
// executor_ref). start() first re-attaches the executor to the jobs an earlier process placed.
//
// Thread-safety: notify(), cancel() and busy() may be called from any thread; start() and stop()
// from the owning thread. mutex_ guards stopping_, generation_ and in_flight_; wake_ signals a
// change of any of them. The executor's callbacks run on its threads (or on the claim thread) and
// call on_result/on_throughput there.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "server/executor/executor.hpp"
#include "storage/job_queue.hpp"
#include "storage/job_snapshots.hpp"
#include "storage/records.hpp"

namespace repose::server {

class Dispatcher {
 public:
  // A refused write of an outcome is retried this often, this many times (then smaller writes).
  static constexpr std::chrono::seconds kRecordRetry{2};
  static constexpr int kRecordAttempts = 15;
  // Runs of one job (interrupted by a server exit or lost by the executor) before it is failed.
  static constexpr int kMaxAttempts = 3;

  // on_result is called after a result was committed; on_throughput with each progress report
  // that measured one (particle steps per second). Either may be empty.
  // Snapshots the runs report (and the final one of each) are kept in `snapshots`.
  Dispatcher(storage::JobQueue& jobs, storage::JobSnapshots& snapshots,
             std::unique_ptr<Executor> executor,
             std::function<void(const storage::ResultRecord&)> on_result,
             std::function<void(double)> on_throughput);
  ~Dispatcher();

  void start();   // re-attaches placed jobs, then starts claiming
  void notify();  // a job was queued
  // Stops this job if the executor runs it. (A cancel requested in the queue while the job is
  // being submitted is forwarded once submit() returns.)
  void cancel(std::int64_t id);
  std::size_t busy() const;  // jobs claimed and not yet recorded
  ExecutorStatus executor_status() const { return executor_->status(); }
  // Stops claiming, asks running jobs to stop at a clean point, puts them back to queued and
  // waits until every outcome is recorded.
  void stop();

 private:
  void run();
  void reattach();
  std::optional<storage::JobRecord> claim();
  void cancel_if_requested(const storage::JobRecord& job);
  JobCallbacks callbacks_for(const storage::JobRecord& job);
  void keep_snapshot(std::int64_t id, const storage::JobSnapshot& snapshot,
                     const std::string& label);
  void finish(const storage::JobRecord& job, JobOutcome outcome);
  void store_outcome(const storage::JobRecord& job, JobOutcome& outcome, bool stopping);
  void record_outcome(const storage::JobRecord& job, JobOutcome& outcome, bool stopping);

  storage::JobQueue& jobs_;
  storage::JobSnapshots& snapshots_;
  const std::unique_ptr<Executor> executor_;
  std::function<void(const storage::ResultRecord&)> on_result_;
  std::function<void(double)> on_throughput_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::uint64_t generation_ = 0;  // bumped by notify()
  std::size_t in_flight_ = 0;     // claimed and not yet recorded
  std::thread thread_;            // the claim thread
};

}  // namespace repose::server
