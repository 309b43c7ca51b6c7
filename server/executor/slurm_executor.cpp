#include "server/executor/slurm_executor.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "api/spec_json.hpp"
#include "engine/drum/spec.hpp"
#include "server/executor/run_dir.hpp"
#include "server/job_result.hpp"
#include "service/log.hpp"
#include "storage/flow_store.hpp"

namespace repose::server {
namespace fs = std::filesystem;
namespace {

constexpr const char* kRefPrefix = "slurm:";

std::string slurm_name(std::int64_t id) {
  return "repose-job-" + std::to_string(id);
}

// For a POSIX shell: 'text' with every ' written as '\''.
std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool under(const std::string& dir, const std::string& root) {
  const std::string prefix = root.back() == '/' ? root : root + "/";
  return dir.rfind(prefix, 0) == 0;
}

// The last few lines of the batch job's output file, for a failure's reason.
std::string output_tail(const std::string& dir, const std::string& slurm_id) {
  std::ifstream in(fs::path(dir) / ("slurm-" + slurm_id + ".out"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
    if (lines.size() > 3) lines.erase(lines.begin());
  }
  std::string tail;
  for (const std::string& l : lines) tail += (tail.empty() ? "" : " | ") + l;
  if (tail.size() > 400) tail = "..." + tail.substr(tail.size() - 400);
  return tail;
}

}  // namespace

bool parse_time_limits(const std::string& text, std::map<std::string, std::string>* out,
                       std::string* error) {
  out->clear();
  std::istringstream in(text);
  for (std::string entry; std::getline(in, entry, ',');) {
    if (entry.empty()) continue;
    const auto eq = entry.find('=');
    const std::string preset = entry.substr(0, eq);
    const auto& names = engine::preset_names();
    if (eq == std::string::npos || eq + 1 == entry.size() ||
        std::find(names.begin(), names.end(), preset) == names.end()) {
      *error = "'" + entry + "' is not PRESET=TIME with PRESET one of the engine's presets";
      return false;
    }
    (*out)[preset] = entry.substr(eq + 1);
  }
  return true;
}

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

std::string SlurmExecutor::attempt_dir(const storage::JobRecord& job) const {
  return (fs::path(config_.workdir) / ("job-" + std::to_string(job.id)) /
          ("attempt-" + std::to_string(job.attempts)))
      .string();
}

bool SlurmExecutor::write_job_files(const storage::JobRecord& job, const std::string& dir,
                                    std::string* error) {
  std::error_code ec;
  fs::remove_all(dir, ec);  // an attempt directory is only ever submitted once
  fs::create_directories(dir, ec);
  if (ec) {
    *error = "cannot create " + dir + ": " + ec.message();
    return false;
  }
  const std::string threads = std::to_string(std::max(1, config_.threads_per_job));
  // A warm-start job rotates on from the nearest flow of its branch that has landed by now, and
  // leaves its own there for later jobs (the flows live under the shared work directory).
  std::string warm_args;
  if (engine::DrumSpec spec; job.warm_start && !parse_job_spec(job, &spec)) {
    const storage::FlowStore flows((fs::path(config_.workdir) / "flows").string());
    const std::string branch = api::branch_key(spec);
    if (const auto found = flows.nearest(branch, {spec.mu_s, spec.mu_r, spec.rpm}))
      warm_args += " --warm-start " + shell_quote(found->path);
    warm_args += " --flow-out " + shell_quote(flows.path_of(branch, job.id));
  }
  std::ostringstream script;
  script << "#!/bin/sh\n"
         << "# Repose job " << job.id << ", attempt " << job.attempts
         << ", written by `repose serve --executor slurm`.\n"
         << "# Slurm starts it in this directory. The run rewrites progress.json and series.csv\n"
         << "# while it goes and writes result.json last; settled beds are shared under\n"
         << "# $REPOSE_STATE_DIR/beds.\n"
         << "export REPOSE_STATE_DIR=" << shell_quote(config_.workdir) << "\n"
         << "export OMP_NUM_THREADS=" << threads << "\n"
         << "exec " << shell_quote(config_.repose_path) << " run spec.json --threads " << threads
         << warm_args << " --out " << shell_quote(dir) << " --json\n";
  if (!run_dir::write_atomically(dir, "spec.json", job_spec_document(job) + "\n") ||
      !run_dir::write_atomically(dir, "job.sh", script.str())) {
    *error = "cannot write the job files in " + dir;
    return false;
  }
  return true;
}

std::vector<std::string> SlurmExecutor::sbatch_args(const storage::JobRecord& job,
                                                    const std::string& dir) const {
  std::vector<std::string> args = {
      "--job-name=" + slurm_name(job.id),
      "--cpus-per-task=" + std::to_string(std::max(1, config_.threads_per_job)),
      "--requeue",
      "--chdir=" + dir,
      "--output=" + (fs::path(dir) / "slurm-%j.out").string(),
  };
  if (auto it = config_.time_limits.find(job.preset); it != config_.time_limits.end())
    args.push_back("--time=" + it->second);
  if (!config_.partition.empty()) args.push_back("--partition=" + config_.partition);
  if (!config_.account.empty()) args.push_back("--account=" + config_.account);
  args.insert(args.end(), config_.extra_args.begin(), config_.extra_args.end());
  return args;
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
  const std::string dir = attempt_dir(job);
  std::string error;
  std::optional<std::string> slurm_id;
  if (write_job_files(job, dir, &error)) {
    slurm_id = client_.submit(sbatch_args(job, dir), (fs::path(dir) / "job.sh").string(), &error);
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
  std::string dir = attempt_dir(job);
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
    if (t->state == "PENDING" || t->state == "CONFIGURING" || t->state == "REQUEUED")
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
        std::lock_guard lock(mutex_);
        t->state = it->second.state;
        continue;
      }
      state = it->second;
    }
    if (!state || state->exit_code.empty()) {
      if (auto known = client_.job_state(t->slurm_id)) state = known;
    }
    if (state && !slurm_state_is_final(state->state)) continue;  // requeued meanwhile
    JobOutcome outcome = conclude(*t, state);
    {
      std::lock_guard lock(mutex_);
      tracked_.erase(t->job.id);
    }
    t->callbacks.finished(std::move(outcome));
  }
}

// What a job Slurm has finished with (or forgotten) ended as. result.json decides when present:
// the run got to the end and said how it went. Without it the run never finished, and Slurm's
// state says why.
JobOutcome SlurmExecutor::conclude(Tracked& t, const std::optional<SlurmJobState>& state) const {
  JobOutcome out;
  out.series = run_dir::read_series(t.dir).value_or(storage::Series{});
  if (const auto result = run_dir::read_result(t.dir)) {
    const std::string status = result->value("status", "");
    if (status == "done") {
      engine::DrumSpec spec;
      if (auto error = parse_job_spec(t.job, &spec)) {
        out.error = *error;
        return out;
      }
      RunNumbers n;
      n.aor_mean_deg = result->value("aor_mean_deg", 0.0);
      n.aor_std_deg = result->value("aor_std_deg", 0.0);
      n.aor_sd_deg = result->value("aor_sd_deg", 0.0);
      n.steady_from_s = result->value("steady_from_s", 0.0);
      n.steady_to_s = result->value("steady_to_s", 0.0);
      n.steady = result->value("steady", false);
      n.n_particles = result->value("n_particles", std::int64_t{0});
      n.wall_time_s = result->value("wall_time_s", 0.0) + result->value("settle_wall_time_s", 0.0);
      n.particle_steps_per_s = result->value("particle_steps_per_s", 0.0);
      if (const auto w = result->find("warm_start"); w != result->end() && w->is_object())
        n.warm_start_job_id = storage::FlowStore::job_of_file(w->value("file", ""));
      out.result =
          job_result(t.job, spec, n, result->value("engine_version", config_.engine_version));
      out.kind = JobOutcome::Kind::kDone;
      return out;
    }
    out.kind = JobOutcome::Kind::kFailed;
    out.error =
        "run " + status + (result->contains("error") ? ": " + result->value("error", "") : "");
    return out;
  }
  const std::string tail = output_tail(t.dir, t.slurm_id);
  if (!state) {
    out.kind = JobOutcome::Kind::kLost;
    out.error = "Slurm no longer knows job " + t.slurm_id + " and it left no result.json";
    return out;
  }
  if (state->state == "CANCELLED" && t.cancel_requested) {
    out.kind = JobOutcome::Kind::kCancelled;
    return out;
  }
  out.kind = JobOutcome::Kind::kLost;
  out.error = "Slurm job " + t.slurm_id + " ended " + state->state;
  if (state->state == "CANCELLED") out.error += " outside Repose (scancel)";
  std::string detail;
  if (!state->reason.empty() && state->reason != "None") detail += "reason " + state->reason;
  if (!state->exit_code.empty())
    detail += (detail.empty() ? "" : ", ") + std::string("exit code ") + state->exit_code;
  if (!detail.empty()) out.error += " (" + detail + ")";
  if (!tail.empty()) out.error += "; its output ends: " + tail;
  return out;
}

}  // namespace repose::server
