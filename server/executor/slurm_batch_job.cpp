#include "server/executor/slurm_batch_job.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "engine/drum/spec.hpp"
#include "server/executor/run_dir.hpp"
#include "server/executor/job_result.hpp"
#include "service/run_job.hpp"
#include "storage/flow_store.hpp"

namespace repose::server {
namespace fs = std::filesystem;
namespace {

// For a POSIX shell: 'text' with every ' written as '\''.
std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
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

std::string slurm_name(std::int64_t id) {
  return "repose-job-" + std::to_string(id);
}

std::string attempt_dir(const SlurmConfig& config, const storage::JobRecord& job) {
  return (fs::path(config.workdir) / ("job-" + std::to_string(job.id)) /
          ("attempt-" + std::to_string(job.attempts)))
      .string();
}

bool write_job_files(const SlurmConfig& config, const storage::JobRecord& job,
                     const std::string& dir, std::string* error) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) {
    *error = "cannot create " + dir + ": " + ec.message();
    return false;
  }
  const std::string threads = std::to_string(std::max(1, config.threads_per_job));
  // The flows live under the shared work directory.
  std::string warm_args;
  if (engine::DrumSpec spec; job.warm_start && !parse_job_spec(job, &spec)) {
    const storage::FlowStore flows((fs::path(config.workdir) / "flows").string());
    if (const auto found = service::nearest_flow(flows, spec))
      warm_args += " --warm-start " + shell_quote(found->path);
    warm_args += " --flow-out " + shell_quote(service::flow_path(flows, spec, job.id));
  }
  std::ostringstream script;
  script << "#!/bin/sh\n"
         << "# Repose job " << job.id << ", attempt " << job.attempts
         << ", written by `repose serve --executor slurm`.\n"
         << "# Slurm starts it in this directory. The run rewrites progress.json and series.csv\n"
         << "# while it goes and writes result.json last; settled beds are shared under\n"
         << "# $REPOSE_STATE_DIR/beds.\n"
         << "export REPOSE_STATE_DIR=" << shell_quote(config.workdir) << "\n"
         << "export OMP_NUM_THREADS=" << threads << "\n"
         << "exec " << shell_quote(config.repose_path) << " run spec.json --threads " << threads
         << warm_args << " --out " << shell_quote(dir) << " --json\n";
  if (!run_dir::write_atomically(dir, "spec.json", job_spec_document(job) + "\n") ||
      !run_dir::write_atomically(dir, "job.sh", script.str())) {
    *error = "cannot write the job files in " + dir;
    return false;
  }
  return true;
}

std::vector<std::string> sbatch_args(const SlurmConfig& config, const storage::JobRecord& job,
                                     const std::string& dir) {
  std::vector<std::string> args = {
      "--job-name=" + slurm_name(job.id),
      "--cpus-per-task=" + std::to_string(std::max(1, config.threads_per_job)),
      "--requeue",
      "--chdir=" + dir,
      "--output=" + (fs::path(dir) / "slurm-%j.out").string(),
  };
  if (auto it = config.time_limits.find(job.preset); it != config.time_limits.end())
    args.push_back("--time=" + it->second);
  if (!config.partition.empty()) args.push_back("--partition=" + config.partition);
  if (!config.account.empty()) args.push_back("--account=" + config.account);
  args.insert(args.end(), config.extra_args.begin(), config.extra_args.end());
  return args;
}

}  // namespace repose::server
