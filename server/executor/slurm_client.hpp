// SlurmClient: the Slurm commands the Slurm executor runs (sbatch, squeue, scontrol, sacct,
// scancel), one method each, and the parsers of what they print. Commands are found on PATH and
// run with a timeout (subprocess.hpp). sacct is optional: small clusters run without accounting,
// and then the finished job's state comes from scontrol alone. Thread-safe: no state but the
// command names.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace repose::server {

// One Slurm job as a command printed it. `state` is the base state (CANCELLED for
// "CANCELLED by 0"); fields the command did not print are empty.
struct SlurmJobState {
  std::string state;
  std::string reason;
  std::string exit_code;  // "0:0" (status:signal)
  std::string work_dir;
};

// A state Slurm never leaves (COMPLETED, FAILED, CANCELLED, TIMEOUT, OUT_OF_MEMORY, NODE_FAIL,
// BOOT_FAIL, DEADLINE, PREEMPTED, ...).
bool slurm_state_is_final(const std::string& state);
// A state of a job Slurm lists but has not started (PENDING, CONFIGURING, REQUEUED).
bool slurm_state_is_waiting(const std::string& state);

// `squeue -h -o "%i|%T|%r|%Z"` lines -> job id -> state.
std::map<std::string, SlurmJobState> parse_squeue(const std::string& out);
// `scontrol show job -o ID` (one line of Key=Value) -> state; nullopt without a JobState.
std::optional<SlurmJobState> parse_scontrol_job(const std::string& out);
// `sacct -n -X -P -o State,ExitCode,Reason,WorkDir` -> state of the first line.
std::optional<SlurmJobState> parse_sacct(const std::string& out);

class SlurmClient {
 public:
  explicit SlurmClient(std::chrono::milliseconds timeout = std::chrono::seconds(30))
      : timeout_(timeout) {}

  // sbatch --parsable ARGS SCRIPT: the new job's id, or nullopt with *error set.
  std::optional<std::string> submit(const std::vector<std::string>& args, const std::string& script,
                                    std::string* error) const;
  // This user's jobs Slurm still lists (pending, running, completing), by id; nullopt with
  // *error when squeue fails (slurmctld unreachable): then nothing can be concluded.
  std::optional<std::map<std::string, SlurmJobState>> queue(std::string* error) const;
  // This user's listed jobs named `name`.
  std::map<std::string, SlurmJobState> find_by_name(const std::string& name) const;
  // A job's state from scontrol while slurmctld remembers it (MinJobAge), else from sacct when
  // accounting is configured; nullopt when neither knows it.
  std::optional<SlurmJobState> job_state(const std::string& id) const;
  // scancel ID; false with *error when scancel fails.
  bool cancel(const std::string& id, std::string* error) const;

 private:
  std::chrono::milliseconds timeout_;
};

}  // namespace repose::server
