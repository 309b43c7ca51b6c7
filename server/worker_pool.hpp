// WorkerPool: N threads that claim queued jobs from the store (transactionally), run each through
// a JobRunner and record the outcome: done (result + series in one transaction), failed (with the
// reason), cancelled, or - when the pool is stopping - back to queued. A write the store refuses
// (disk full) is retried; a job is never left `running` while the store accepts any write.
// Thread-safe: notify(), cancel() and busy() may be called from any thread; start()/stop() from the
// owning thread.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "storage/store.hpp"

namespace repose::server {

// What a runner reports while it runs.
struct RunReport {
  storage::JobProgress progress;
  double particle_steps_per_s = 0.0;
};

struct JobOutcome {
  enum class Kind { kDone, kFailed, kCancelled };
  Kind kind = Kind::kFailed;
  storage::ResultRecord result;  // kDone
  storage::Series series;        // whatever was sampled
  std::string error;             // kFailed
};

// Runs one job on the calling thread. Must return soon (within ~1 s) after *cancel turns true,
// with kind kCancelled.
using JobRunner =
    std::function<JobOutcome(const storage::JobRecord& job, const std::atomic<bool>& cancel,
                             const std::function<void(const RunReport&)>& report)>;

class WorkerPool {
 public:
  // A refused write of an outcome is retried this often, this many times (then smaller writes).
  static constexpr std::chrono::seconds kRecordRetry{2};
  static constexpr int kRecordAttempts = 15;

  // on_result is called (on the worker thread) after a result was committed.
  WorkerPool(storage::Store& store, JobRunner runner, int workers,
             std::function<void(const storage::ResultRecord&)> on_result,
             std::function<void(double)> on_throughput);
  ~WorkerPool();

  void start();
  void notify();                 // a job was queued
  void cancel(std::int64_t id);  // stop this job if a worker runs it
  std::size_t busy() const { return busy_.load(); }
  // Stops claiming, asks running jobs to stop at a clean point, puts them back to queued and
  // joins the threads.
  void stop();

 private:
  void run_worker(int index);
  void run_one(const storage::JobRecord& job, int index);
  void store_outcome(const storage::JobRecord& job, JobOutcome& outcome, bool stopping);
  void record_outcome(const storage::JobRecord& job, JobOutcome& outcome, bool stopping);

  storage::Store& store_;
  JobRunner runner_;
  int workers_;
  std::function<void(const storage::ResultRecord&)> on_result_;
  std::function<void(double)> on_throughput_;

  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::uint64_t generation_ = 0;                                        // bumped by notify()
  std::map<std::int64_t, std::shared_ptr<std::atomic<bool>>> running_;  // job id -> cancel flag
  std::atomic<std::size_t> busy_{0};
  std::vector<std::thread> threads_;
};

}  // namespace repose::server
