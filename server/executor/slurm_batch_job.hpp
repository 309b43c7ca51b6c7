// What one Repose job is as a Slurm batch job: the executor's configuration, the job's name in
// Slurm (repose-job-<id>), its attempt directory, the files written there (spec.json: the spec
// resolved at intake; job.sh: `repose run spec.json --out DIR`, with --warm-start/--flow-out for
// a warm-start job) and its sbatch arguments. Stateless functions; thread-safe.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "storage/records.hpp"

namespace repose::server {

struct SlurmConfig {
  std::string workdir;      // absolute; shared with the compute nodes
  std::string repose_path;  // the repose binary as the nodes see it (absolute)
  std::string partition;    // empty: the cluster's default
  std::string account;      // empty: none
  std::map<std::string, std::string> time_limits;  // preset -> sbatch --time (absent: none)
  std::vector<std::string> extra_args;             // more sbatch arguments, as given
  int threads_per_job = 1;                         // --cpus-per-task and the run's --threads
  int max_jobs = 64;                               // capacity(): jobs in Slurm at once
  double poll_s = 2.0;                             // seconds between squeue polls
  std::string engine_version;                      // stamped on results whose run lacks one
};

// "tiny=00:30:00,quick=04:00:00" -> {tiny: 00:30:00, quick: 04:00:00}; false with *error naming
// the bad entry (presets must be engine preset names).
bool parse_time_limits(const std::string& text, std::map<std::string, std::string>* out,
                       std::string* error);

// The batch job's name: "repose-job-<id>".
std::string slurm_name(std::int64_t id);

// WORKDIR/job-<id>/attempt-<n>.
std::string attempt_dir(const SlurmConfig& config, const storage::JobRecord& job);

// Writes spec.json and job.sh into a fresh `dir` (an attempt directory is only ever submitted
// once). A warm-start job rotates on from the nearest flow of its branch that has landed by now
// under WORKDIR/flows, and leaves its own there for later jobs. False with *error set.
bool write_job_files(const SlurmConfig& config, const storage::JobRecord& job,
                     const std::string& dir, std::string* error);

// sbatch's arguments for the job in `dir`: name, CPUs, --requeue, directory, output file, the
// preset's time limit, partition, account and the extra arguments.
std::vector<std::string> sbatch_args(const SlurmConfig& config, const storage::JobRecord& job,
                                     const std::string& dir);

}  // namespace repose::server
