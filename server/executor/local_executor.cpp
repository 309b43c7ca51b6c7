#include "server/executor/local_executor.hpp"

#include <algorithm>

#include "service/log.hpp"

namespace repose::server {

LocalExecutor::LocalExecutor(JobRunner runner, int workers)
    : runner_(std::move(runner)), workers_(std::max(1, workers)) {
  for (int i = 0; i < workers_; ++i) threads_.emplace_back([this, i] { run_worker(i); });
}

LocalExecutor::~LocalExecutor() {
  stop();
}

void LocalExecutor::submit(const storage::JobRecord& job, JobCallbacks callbacks) {
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  {
    std::lock_guard lock(mutex_);
    cancels_[job.id] = cancel;
    ++submitted_;
    pending_.push_back({job, std::move(callbacks), std::move(cancel)});
  }
  ready_.notify_one();
}

void LocalExecutor::cancel(std::int64_t id) {
  std::lock_guard lock(mutex_);
  if (auto it = cancels_.find(id); it != cancels_.end()) it->second->store(true);
}

void LocalExecutor::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    for (auto& [id, flag] : cancels_) flag->store(true);
  }
  ready_.notify_all();
  for (auto& t : threads_) t.join();
  threads_.clear();
}

ExecutorStatus LocalExecutor::status() const {
  std::lock_guard lock(mutex_);
  ExecutorStatus s;
  s.kind = "local";
  s.config = {{"workers", std::to_string(workers_)}};
  s.submitted = submitted_;
  s.pending = static_cast<std::int64_t>(pending_.size());
  s.running = static_cast<std::int64_t>(cancels_.size()) - s.pending;
  return s;
}

void LocalExecutor::run_worker(int index) {
  while (true) {
    Task task;
    {
      std::unique_lock lock(mutex_);
      ready_.wait(lock, [&] { return stopping_ || !pending_.empty(); });
      if (pending_.empty()) return;  // stopping, and every submitted job taken
      task = std::move(pending_.front());
      pending_.pop_front();
    }
    run_one(task, index);
  }
}

void LocalExecutor::run_one(Task& task, int index) {
  service::log_line("worker " + std::to_string(index) + ": " + job_label(task.job) +
                    " queued -> running");
  JobOutcome outcome;
  try {
    outcome = runner_(task.job, *task.cancel, task.callbacks.progress);
  } catch (const std::exception& e) {
    outcome.kind = JobOutcome::Kind::kFailed;
    outcome.error = e.what();
  }
  {
    std::lock_guard lock(mutex_);
    cancels_.erase(task.job.id);
  }
  task.callbacks.finished(std::move(outcome));
}

}  // namespace repose::server
