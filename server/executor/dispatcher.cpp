#include "server/executor/dispatcher.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "service/log.hpp"

namespace repose::server {

Dispatcher::Dispatcher(storage::JobQueue& jobs, storage::JobSnapshots& snapshots,
                       std::unique_ptr<Executor> executor,
                       std::function<void(const storage::ResultRecord&)> on_result,
                       std::function<void(double)> on_throughput)
    : jobs_(jobs),
      snapshots_(snapshots),
      executor_(std::move(executor)),
      on_result_(std::move(on_result)),
      on_throughput_(std::move(on_throughput)) {}

Dispatcher::~Dispatcher() {
  stop();
}

void Dispatcher::start() {
  reattach();
  thread_ = std::thread([this] { run(); });
}

// Jobs an earlier process placed outside itself (Slurm) and that are still running: followed
// again rather than run twice. Those the executor cannot follow are queued again.
void Dispatcher::reattach() {
  std::vector<storage::JobRecord> placed;
  try {
    placed = jobs_.running_placed();
  } catch (const std::exception& e) {
    service::log_line(std::string("dispatcher: listing placed jobs failed: ") + e.what());
  }
  for (const storage::JobRecord& job : placed) {
    {
      std::lock_guard lock(mutex_);
      ++in_flight_;
    }
    if (executor_->attach(job, callbacks_for(job))) {
      service::log_line(job_label(job) + ": re-attached to " + job.executor_ref);
      cancel_if_requested(job);
      continue;
    }
    {
      std::lock_guard lock(mutex_);
      --in_flight_;
    }
    try {
      jobs_.requeue(job.id);
      service::log_line(job_label(job) + " running -> queued (placed as " + job.executor_ref +
                        ", which this executor cannot follow)");
    } catch (const std::exception& e) {
      service::log_line(job_label(job) + ": requeue failed: " + e.what());
    }
  }
}

void Dispatcher::notify() {
  {
    std::lock_guard lock(mutex_);
    ++generation_;
  }
  wake_.notify_all();
}

void Dispatcher::cancel(std::int64_t id) {
  executor_->cancel(id);
}

std::size_t Dispatcher::busy() const {
  std::lock_guard lock(mutex_);
  return in_flight_;
}

// The claim thread is joined before the executor stops, so a job it submitted as stop() began is
// cancelled by the executor's stop() and goes back to queued like any other running job.
void Dispatcher::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  executor_->stop();
}

void Dispatcher::run() {
  const auto capacity = static_cast<std::size_t>(std::max(1, executor_->capacity()));
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    if (in_flight_ >= capacity) {
      wake_.wait(lock, [&] { return stopping_ || in_flight_ < capacity; });
      continue;
    }
    const std::uint64_t seen = generation_;
    lock.unlock();
    std::optional<storage::JobRecord> job = claim();
    lock.lock();
    if (!job) {
      // Nothing queued: sleep until notified (or a second passes, to pick up jobs queued by
      // another process on the same file).
      wake_.wait_for(lock, std::chrono::seconds(1),
                     [&] { return stopping_ || generation_ != seen; });
      continue;
    }
    ++in_flight_;
    lock.unlock();
    executor_->submit(*job, callbacks_for(*job));
    cancel_if_requested(*job);
    lock.lock();
  }
}

std::optional<storage::JobRecord> Dispatcher::claim() {
  try {
    return jobs_.claim_next();
  } catch (const std::exception& e) {
    service::log_line(std::string("dispatcher: claim failed: ") + e.what());
    return std::nullopt;
  }
}

// A cancel requested after the claim but before submit() found no job to stop in the executor;
// the queue still has the request. (One asked after this check reaches the submitted job.)
void Dispatcher::cancel_if_requested(const storage::JobRecord& job) {
  try {
    if (jobs_.cancel_requested(job.id)) executor_->cancel(job.id);
  } catch (const std::exception& e) {
    service::log_line(job_label(job) + ": reading its cancel request failed: " + e.what());
  }
}

JobCallbacks Dispatcher::callbacks_for(const storage::JobRecord& job) {
  JobCallbacks callbacks;
  callbacks.placed = [this, id = job.id, label = job_label(job)](const std::string& ref) {
    try {
      jobs_.set_executor_ref(id, ref);
    } catch (const std::exception& e) {
      service::log_line(label + ": recording where it runs (" + ref + ") failed: " + e.what());
    }
  };
  // Held by the executor (Slurm PENDING): "pending"; started: "fill", as at the claim, until the
  // run reports its own phase.
  callbacks.waiting = [this, id = job.id, label = job_label(job)](bool waiting) {
    try {
      jobs_.set_phase(id, waiting ? "pending" : "fill");
    } catch (const std::exception& e) {
      service::log_line(label + ": recording its phase failed: " + e.what());
    }
  };
  callbacks.progress = [this, id = job.id, label = job_label(job)](const RunReport& r) {
    try {
      jobs_.update_progress(id, r.progress, r.series_so_far ? &*r.series_so_far : nullptr);
    } catch (const std::exception& e) {
      service::log_line(label + ": progress update failed: " + e.what());
    }
    if (r.snapshot) keep_snapshot(id, *r.snapshot, label);
    if (on_throughput_ && r.particle_steps_per_s > 0) on_throughput_(r.particle_steps_per_s);
  };
  callbacks.finished = [this, job](JobOutcome outcome) { finish(job, std::move(outcome)); };
  return callbacks;
}

// A snapshot is a picture, not part of the outcome: one the store refuses is logged and dropped.
void Dispatcher::keep_snapshot(std::int64_t id, const storage::JobSnapshot& snapshot,
                               const std::string& label) {
  try {
    snapshots_.put(id, snapshot);
  } catch (const std::exception& e) {
    service::log_line(label + ": storing its particle snapshot failed: " + e.what());
  }
}

void Dispatcher::finish(const storage::JobRecord& job, JobOutcome outcome) {
  if (outcome.snapshot) keep_snapshot(job.id, *outcome.snapshot, job_label(job));
  bool stopping = false;
  {
    std::lock_guard lock(mutex_);
    stopping = stopping_;
  }
  record_outcome(job, outcome, stopping);
  {
    std::lock_guard lock(mutex_);
    --in_flight_;
  }
  wake_.notify_all();
}

// One attempt at storing what a run ended with. Throws when the store refuses (disk full, ...).
void Dispatcher::store_outcome(const storage::JobRecord& job, JobOutcome& outcome, bool stopping) {
  switch (outcome.kind) {
    case JobOutcome::Kind::kDone: {
      const std::int64_t result_id = jobs_.complete(job.id, outcome.result, outcome.series);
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
      jobs_.fail(job.id, outcome.error, outcome.series);
      service::log_line(job_label(job) + " running -> failed: " + outcome.error);
      return;
    case JobOutcome::Kind::kCancelled:
      if (jobs_.cancel_requested(job.id)) {
        jobs_.mark_cancelled(job.id, outcome.series);
        service::log_line(job_label(job) + " running -> cancelled");
      } else if (stopping) {
        jobs_.requeue(job.id);
        service::log_line(job_label(job) + " running -> queued (server stopping)");
      } else {
        jobs_.fail(job.id, "the run stopped without a cancel request", outcome.series);
        service::log_line(job_label(job) + " running -> failed: stopped without a cancel request");
      }
      return;
    case JobOutcome::Kind::kLost:
      if (jobs_.cancel_requested(job.id)) {
        jobs_.mark_cancelled(job.id, outcome.series);
        service::log_line(job_label(job) + " running -> cancelled (" + outcome.error + ")");
      } else if (jobs_.retry_or_fail(job.id, outcome.error, kMaxAttempts, outcome.series)) {
        service::log_line(job_label(job) + " running -> queued again: " + outcome.error);
        notify();
      } else {
        service::log_line(job_label(job) + " running -> failed: " + outcome.error);
      }
      return;
    case JobOutcome::Kind::kDetached:
      service::log_line(job_label(job) + ": left running (" + outcome.error + ")");
      return;
  }
}

// Stores the outcome, retrying while the store refuses (a full disk frees up, a lock clears):
// every kRecordRetry, kRecordAttempts times. A result that still cannot be stored is given up
// as the job's failure ("could not be stored") so that a smaller write may still succeed; when
// the dispatcher stops meanwhile the job goes back to the queue. Only if even that write fails is
// the job left `running`, for the next start's recovery to requeue.
void Dispatcher::record_outcome(const storage::JobRecord& job, JobOutcome& outcome, bool stopping) {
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
    if (stopping && outcome.kind != JobOutcome::Kind::kCancelled &&
        outcome.kind != JobOutcome::Kind::kDetached) {
      outcome = JobOutcome{JobOutcome::Kind::kCancelled, {}, std::move(outcome.series), {}, {}};
    } else if (attempt >= kRecordAttempts && outcome.kind == JobOutcome::Kind::kDone) {
      outcome = JobOutcome{JobOutcome::Kind::kFailed,
                           {},
                           {},
                           "the result could not be stored after " + std::to_string(attempt) +
                               " attempts (see the server log)",
                           {}};
    } else if (attempt >= 2 * kRecordAttempts) {
      service::log_line(job_label(job) + ": giving up; left running for the next start to requeue");
      return;
    }
  }
}

}  // namespace repose::server
