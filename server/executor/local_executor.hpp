// LocalExecutor: the `local` Executor. Runs each submitted job in this process on one of
// `workers` threads through a JobRunner (engine_runner.hpp: the DEM engine); capacity() is the
// number of workers.
//
// Thread-safety: as Executor says. mutex_ guards stopping_, pending_ and cancels_; ready_ signals
// a submit or stop(). A job's runner and callbacks run on the worker thread that took it.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "server/executor/executor.hpp"

namespace repose::server {

// Runs one job on the calling thread. Must return soon (within ~1 s) after *cancel turns true,
// with kind kCancelled.
using JobRunner =
    std::function<JobOutcome(const storage::JobRecord& job, const std::atomic<bool>& cancel,
                             const std::function<void(const RunReport&)>& report)>;

class LocalExecutor final : public Executor {
 public:
  // Starts the worker threads (at least one); they wait for submit().
  LocalExecutor(JobRunner runner, int workers);
  ~LocalExecutor() override;

  int capacity() const override { return workers_; }
  void submit(const storage::JobRecord& job, JobCallbacks callbacks) override;
  void cancel(std::int64_t id) override;
  // Jobs still waiting for a thread are run too, with their cancel flag already set.
  void stop() override;
  ExecutorStatus status() const override;

 private:
  struct Task {
    storage::JobRecord job;
    JobCallbacks callbacks;
    std::shared_ptr<std::atomic<bool>> cancel;
  };
  void run_worker(int index);
  void run_one(Task& task, int index);

  JobRunner runner_;
  const int workers_;

  mutable std::mutex mutex_;
  std::condition_variable ready_;
  bool stopping_ = false;
  std::int64_t submitted_ = 0;
  std::deque<Task> pending_;                                            // submitted, not yet taken
  std::map<std::int64_t, std::shared_ptr<std::atomic<bool>>> cancels_;  // unfinished job -> flag
  std::vector<std::thread> threads_;
};

}  // namespace repose::server
