#include "server/worker_pool.hpp"

#include <chrono>
#include <cstdio>

#include "service/log.hpp"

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
      job = store_.jobs().claim_next();
    } catch (const std::exception& e) {
      service::log_line(std::string("worker ") + std::to_string(index) + ": claim failed: " + e.what());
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

// One attempt at storing what a run ended with. Throws when the store refuses (disk full, ...).
void WorkerPool::store_outcome(const storage::JobRecord& job, JobOutcome& outcome, bool stopping) {
  switch (outcome.kind) {
    case JobOutcome::Kind::kDone: {
      const std::int64_t result_id = store_.jobs().complete(job.id, outcome.result, outcome.series);
      outcome.result.id = result_id;
      outcome.result.job_id = job.id;
      char tail[96];
      std::snprintf(tail, sizeof tail, " running -> done (aor %.2f deg, result %lld)",
                    outcome.result.aor_mean_deg, static_cast<long long>(result_id));
      service::log_line(job_label(job) + tail);
      if (on_result_) on_result_(outcome.result);
      return;
    }
    case JobOutcome::Kind::kFailed:
      store_.jobs().fail(job.id, outcome.error, outcome.series);
      service::log_line(job_label(job) + " running -> failed: " + outcome.error);
      return;
    case JobOutcome::Kind::kCancelled:
      if (store_.jobs().cancel_requested(job.id)) {
        store_.jobs().mark_cancelled(job.id, outcome.series);
        service::log_line(job_label(job) + " running -> cancelled");
      } else if (stopping) {
        store_.jobs().requeue(job.id);
        service::log_line(job_label(job) + " running -> queued (server stopping)");
      } else {
        store_.jobs().fail(job.id, "the run stopped without a cancel request", outcome.series);
        service::log_line(job_label(job) + " running -> failed: stopped without a cancel request");
      }
      return;
  }
}

// Stores the outcome, retrying while the store refuses (a full disk frees up, a lock clears):
// every kRecordRetry, kRecordAttempts times. A result that still cannot be stored is given up
// as the job's failure ("could not be stored") so that a smaller write may still succeed; when
// the pool stops meanwhile the job goes back to the queue. Only if even that write fails is the
// job left `running`, for the next start's recovery to requeue.
void WorkerPool::record_outcome(const storage::JobRecord& job, JobOutcome& outcome, bool stopping) {
  for (int attempt = 1;; ++attempt) {
    try {
      store_outcome(job, outcome, stopping);
      return;
    } catch (const std::exception& e) {
      service::log_line(job_label(job) + ": recording the outcome failed (attempt " +
               std::to_string(attempt) + "): " + e.what());
    }
    {
      std::unique_lock lock(mutex_);
      if (!stopping_) wake_.wait_for(lock, kRecordRetry, [&] { return stopping_; });
      stopping = stopping || stopping_;
    }
    if (stopping && outcome.kind != JobOutcome::Kind::kCancelled) {
      outcome = JobOutcome{JobOutcome::Kind::kCancelled, {}, std::move(outcome.series), {}};
    } else if (attempt >= kRecordAttempts && outcome.kind == JobOutcome::Kind::kDone) {
      outcome = JobOutcome{JobOutcome::Kind::kFailed,
                           {},
                           {},
                           "the result could not be stored after " + std::to_string(attempt) +
                               " attempts (see the server log)"};
    } else if (attempt >= 2 * kRecordAttempts) {
      service::log_line(job_label(job) + ": giving up; left running for the next start to requeue");
      return;
    }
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
  service::log_line("worker " + std::to_string(index) + ": " + job_label(job) + " queued -> running");
  const auto report = [&](const RunReport& r) {
    try {
      store_.jobs().update_progress(job.id, r.progress);
    } catch (const std::exception& e) {
      service::log_line(job_label(job) + ": progress update failed: " + e.what());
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
  record_outcome(job, outcome, stopping);
  busy_.fetch_sub(1);
}

}  // namespace repose::server
