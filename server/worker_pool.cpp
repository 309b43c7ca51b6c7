#include "server/worker_pool.hpp"

#include <chrono>
#include <cstdio>

#include "server/log.hpp"

namespace repose::server {
namespace {

std::string job_label(const storage::JobRecord& job) {
  return "job " + std::to_string(job.id) + " (" + job.preset + ")";
}

}  // namespace

WorkerPool::WorkerPool(storage::Store& store, JobRunner runner, int workers,
                       std::function<void(const storage::ResultRecord&)> on_result,
                       std::function<void(double)> on_throughput)
    : store_(store),
      runner_(std::move(runner)),
      workers_(std::max(1, workers)),
      on_result_(std::move(on_result)),
      on_throughput_(std::move(on_throughput)) {}

WorkerPool::~WorkerPool() {
  stop();
}

void WorkerPool::start() {
  for (int i = 0; i < workers_; ++i) threads_.emplace_back([this, i] { run_worker(i); });
}

void WorkerPool::notify() {
  {
    std::lock_guard lock(mutex_);
    ++generation_;
  }
  wake_.notify_all();
}

void WorkerPool::cancel(std::int64_t id) {
  std::lock_guard lock(mutex_);
  if (auto it = running_.find(id); it != running_.end()) it->second->store(true);
}

void WorkerPool::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_ && threads_.empty()) return;
    stopping_ = true;
    for (auto& [id, flag] : running_) flag->store(true);
  }
  wake_.notify_all();
  for (auto& t : threads_) t.join();
  threads_.clear();
}

void WorkerPool::run_worker(int index) {
  while (true) {
    std::uint64_t seen = 0;
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      seen = generation_;
    }
    std::optional<storage::JobRecord> job;
    try {
      job = store_.claim_next_job();
    } catch (const std::exception& e) {
      log_line(std::string("worker ") + std::to_string(index) + ": claim failed: " + e.what());
    }
    if (job) {
      run_one(*job, index);
      continue;
    }
    // Nothing queued: sleep until notified (or a second passes, to pick up jobs queued by
    // another process on the same file).
    std::unique_lock lock(mutex_);
    wake_.wait_for(lock, std::chrono::seconds(1), [&] { return stopping_ || generation_ != seen; });
  }
}

void WorkerPool::run_one(const storage::JobRecord& job, int index) {
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  {
    std::lock_guard lock(mutex_);
    running_[job.id] = cancel;
    if (stopping_) cancel->store(true);
  }
  busy_.fetch_add(1);
  log_line("worker " + std::to_string(index) + ": " + job_label(job) + " queued -> running");
  const auto report = [&](const RunReport& r) {
    try {
      store_.update_progress(job.id, r.progress);
    } catch (const std::exception& e) {
      log_line(job_label(job) + ": progress update failed: " + e.what());
    }
    if (on_throughput_ && r.particle_steps_per_s > 0) on_throughput_(r.particle_steps_per_s);
  };
  JobOutcome outcome;
  try {
    outcome = runner_(job, *cancel, report);
  } catch (const std::exception& e) {
    outcome.kind = JobOutcome::Kind::kFailed;
    outcome.error = e.what();
  }
  bool stopping = false;
  {
    std::lock_guard lock(mutex_);
    running_.erase(job.id);
    stopping = stopping_;
  }
  try {
    switch (outcome.kind) {
      case JobOutcome::Kind::kDone: {
        const std::int64_t result_id = store_.complete_job(job.id, outcome.result, outcome.series);
        outcome.result.id = result_id;
        outcome.result.job_id = job.id;
        char tail[96];
        std::snprintf(tail, sizeof tail, " running -> done (aor %.2f deg, result %lld)",
                      outcome.result.aor_mean_deg, static_cast<long long>(result_id));
        log_line(job_label(job) + tail);
        if (on_result_) on_result_(outcome.result);
        break;
      }
      case JobOutcome::Kind::kFailed:
        store_.fail_job(job.id, outcome.error, outcome.series);
        log_line(job_label(job) + " running -> failed: " + outcome.error);
        break;
      case JobOutcome::Kind::kCancelled:
        if (store_.cancel_requested(job.id)) {
          store_.mark_cancelled(job.id, outcome.series);
          log_line(job_label(job) + " running -> cancelled");
        } else if (stopping) {
          store_.requeue_job(job.id);
          log_line(job_label(job) + " running -> queued (server stopping)");
        } else {
          store_.fail_job(job.id, "the run stopped without a cancel request", outcome.series);
          log_line(job_label(job) + " running -> failed: stopped without a cancel request");
        }
        break;
    }
  } catch (const std::exception& e) {
    log_line(job_label(job) + ": recording the outcome failed: " + e.what());
  }
  busy_.fetch_sub(1);
}

}  // namespace repose::server
