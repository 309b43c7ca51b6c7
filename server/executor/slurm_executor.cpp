#include "server/executor/slurm_executor.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "server/executor/run_dir.hpp"
#include "server/executor/slurm_outcome.hpp"
#include "service/log.hpp"

namespace repose::server {
namespace fs = std::filesystem;
namespace {

constexpr const char* kRefPrefix = "slurm:";

bool under(const std::string& dir, const std::string& root) {
  const std::string prefix = root.back() == '/' ? root : root + "/";
  return dir.rfind(prefix, 0) == 0;
}

}  // namespace

SlurmExecutor::SlurmExecutor(SlurmConfig config, SlurmClient client)
    : config_(std::move(config)), client_(client) {
  std::error_code ec;
  fs::create_directories(config_.workdir, ec);
  if (ec || !fs::is_directory(config_.workdir)) {
    throw std::runtime_error("--slurm-workdir " + config_.workdir +
                             " cannot be created: " + ec.message());
  }
  poller_ = std::thread([this] { poll_loop(); });
}

SlurmExecutor::~SlurmExecutor() {
  stop();
}

void SlurmExecutor::submit(const storage::JobRecord& job, JobCallbacks callbacks) {
  // Submitted by an earlier daemon that died before recording it: adopt, never submit twice.
  for (const auto& [slurm_id, state] : client_.find_by_name(slurm_name(job.id))) {
    if (!under(state.work_dir, config_.workdir)) continue;
    service::log_line(job_label(job) + ": adopting Slurm job " + slurm_id +
                      ", submitted before a restart");
    if (callbacks.placed) callbacks.placed(kRefPrefix + slurm_id);
    track(job, std::move(callbacks), slurm_id, state.work_dir);
    return;
  }
  const std::string dir = attempt_dir(config_, job);
  std::string error;
  std::optional<std::string> slurm_id;
  if (write_job_files(config_, job, dir, &error)) {
    slurm_id =
        client_.submit(sbatch_args(config_, job, dir), (fs::path(dir) / "job.sh").string(), &error);
  }
  if (!slurm_id) {
    callbacks.finished(JobOutcome{JobOutcome::Kind::kLost, {}, {}, error, {}});
    return;
  }
  {
    std::lock_guard lock(mutex_);
    ++submitted_;
  }
  service::log_line(job_label(job) + " queued -> running as Slurm job " + *slurm_id + " (" + dir +
                    ")");
  if (callbacks.placed) callbacks.placed(kRefPrefix + *slurm_id);
  track(job, std::move(callbacks), *slurm_id, dir);
}

bool SlurmExecutor::attach(const storage::JobRecord& job, JobCallbacks callbacks) {
  if (job.executor_ref.rfind(kRefPrefix, 0) != 0) return false;
  const std::string slurm_id = job.executor_ref.substr(std::string(kRefPrefix).size());
  std::string dir = attempt_dir(config_, job);
  if (auto state = client_.job_state(slurm_id); state && under(state->work_dir, config_.workdir))
    dir = state->work_dir;
  track(job, std::move(callbacks), slurm_id, dir);
  return true;
}

void SlurmExecutor::track(const storage::JobRecord& job, JobCallbacks callbacks,
                          const std::string& slurm_id, const std::string& dir) {
  auto t = std::make_shared<Tracked>();
  t->job = job;
  t->callbacks = std::move(callbacks);
  t->slurm_id = slurm_id;
  t->dir = dir;
  std::lock_guard lock(mutex_);
  tracked_[job.id] = std::move(t);
}

void SlurmExecutor::cancel(std::int64_t id) {
  {
    std::lock_guard lock(mutex_);
    auto it = tracked_.find(id);
    if (it == tracked_.end()) return;
    it->second->cancel_requested = true;
  }
  wake_.notify_all();
}

void SlurmExecutor::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (poller_.joinable()) poller_.join();
  std::map<std::int64_t, std::shared_ptr<Tracked>> left;
  {
    std::lock_guard lock(mutex_);
    left.swap(tracked_);
  }
  for (auto& [id, t] : left) {
    t->callbacks.finished(
        JobOutcome{JobOutcome::Kind::kDetached,
                   {},
                   {},
                   "Slurm job " + t->slurm_id + " goes on; the next start re-attaches to it",
                   {}});
  }
}

ExecutorStatus SlurmExecutor::status() const {
  ExecutorStatus s;
  s.kind = "slurm";
  std::string limits;
  for (const auto& [preset, limit] : config_.time_limits)
    limits += (limits.empty() ? "" : ",") + preset + "=" + limit;
  std::string extra;
  for (const std::string& a : config_.extra_args) extra += (extra.empty() ? "" : " ") + a;
  s.config = {{"slurm_workdir", config_.workdir},
              {"slurm_repose_path", config_.repose_path},
              {"slurm_partition", config_.partition},
              {"slurm_account", config_.account},
              {"slurm_time_limit", limits},
              {"slurm_extra_args", extra},
              {"slurm_max_jobs", std::to_string(config_.max_jobs)},
              {"slurm_poll_s", std::to_string(config_.poll_s)},
              {"threads_per_job", std::to_string(config_.threads_per_job)}};
  std::lock_guard lock(mutex_);
  s.submitted = submitted_;
  for (const auto& [id, t] : tracked_) {
    if (slurm_state_is_waiting(t->state))
      ++s.pending;
    else
      ++s.running;
  }
  return s;
}

void SlurmExecutor::poll_loop() {
  const auto interval = std::chrono::duration<double>(std::max(0.05, config_.poll_s));
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    // A cancel waiting to be sent is acted on at once (wait_for checks the predicate first).
    wake_.wait_for(lock, std::chrono::duration_cast<std::chrono::milliseconds>(interval), [&] {
      return stopping_ || std::any_of(tracked_.begin(), tracked_.end(), [](const auto& e) {
               return e.second->cancel_requested && !e.second->cancel_sent;
             });
    });
    if (stopping_) break;
    lock.unlock();
    poll_once();
    lock.lock();
  }
}

void SlurmExecutor::report_progress(Tracked& t) {
  std::ifstream in(fs::path(t.dir) / run_dir::kProgressFile);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty() || text == t.last_progress) return;
  std::optional<RunReport> report = run_dir::read_progress(t.dir);
  if (!report) return;
  t.last_progress = text;
  report->series_so_far = run_dir::read_series(t.dir);
  t.callbacks.progress(*report);
}

void SlurmExecutor::report_waiting(Tracked& t, bool waiting) {
  if (waiting == t.waiting) return;
  t.waiting = waiting;
  // Once the run has reported, its progress holds the phase.
  if (t.callbacks.waiting && (waiting || t.last_progress.empty())) t.callbacks.waiting(waiting);
}

void SlurmExecutor::poll_once() {
  std::vector<std::shared_ptr<Tracked>> jobs;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, t] : tracked_) jobs.push_back(t);
  }
  for (const auto& t : jobs) {
    bool send = false;
    {
      std::lock_guard lock(mutex_);
      send = t->cancel_requested && !t->cancel_sent;
      if (send) t->cancel_sent = true;
    }
    if (!send) continue;
    std::string error;
    if (client_.cancel(t->slurm_id, &error)) {
      service::log_line(job_label(t->job) + ": scancel " + t->slurm_id);
    } else {
      service::log_line(job_label(t->job) + ": " + error);
    }
  }
  if (jobs.empty()) return;
  std::string error;
  const auto queue = client_.queue(&error);
  if (!queue) {
    service::log_line("slurm executor: " + error + " (nothing concluded; retrying)");
    return;
  }
  for (const auto& t : jobs) {
    report_progress(*t);
    std::optional<SlurmJobState> state;
    if (auto it = queue->find(t->slurm_id); it != queue->end()) {
      if (!slurm_state_is_final(it->second.state)) {
        {
          std::lock_guard lock(mutex_);
          t->state = it->second.state;
        }
        report_waiting(*t, slurm_state_is_waiting(it->second.state));
        continue;
      }
      state = it->second;
    }
    if (!state || state->exit_code.empty()) {
      if (auto known = client_.job_state(t->slurm_id)) state = known;
    }
    if (state && !slurm_state_is_final(state->state)) continue;  // requeued meanwhile
    JobOutcome outcome = conclude_slurm_job({t->job, t->slurm_id, t->dir, t->cancel_requested},
                                            state, config_.engine_version);
    {
      std::lock_guard lock(mutex_);
      tracked_.erase(t->job.id);
    }
    t->callbacks.finished(std::move(outcome));
  }
}

}  // namespace repose::server
