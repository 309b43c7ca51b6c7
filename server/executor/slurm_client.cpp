#include "server/executor/slurm_client.hpp"

#include <array>
#include <sstream>

#include "server/executor/subprocess.hpp"

namespace repose::server {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

// "CANCELLED by 1000" -> "CANCELLED"; "COMPLETED+" (a requeued array's) -> "COMPLETED".
std::string base_state(const std::string& s) {
  std::string out = trim(s);
  if (const auto space = out.find(' '); space != std::string::npos) out.resize(space);
  while (!out.empty() && out.back() == '+') out.pop_back();
  return out;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) fields.push_back(field);
  if (!line.empty() && line.back() == sep) fields.emplace_back();
  return fields;
}

// The value of " Key=" in scontrol's one-line output, up to the next space.
std::string scontrol_value(const std::string& line, const std::string& key) {
  std::size_t at = 0;
  while ((at = line.find(key + "=", at)) != std::string::npos) {
    if (at == 0 || line[at - 1] == ' ') {
      const std::size_t from = at + key.size() + 1;
      const std::size_t to = line.find(' ', from);
      return line.substr(from, to == std::string::npos ? std::string::npos : to - from);
    }
    at += key.size();
  }
  return {};
}

}  // namespace

bool slurm_state_is_final(const std::string& state) {
  static const std::array<const char*, 11> kFinal = {
      "COMPLETED", "FAILED",   "CANCELLED", "TIMEOUT",      "OUT_OF_MEMORY", "NODE_FAIL",
      "BOOT_FAIL", "DEADLINE", "PREEMPTED", "SPECIAL_EXIT", "REVOKED"};
  const std::string base = base_state(state);
  for (const char* s : kFinal) {
    if (base == s) return true;
  }
  return false;
}

bool slurm_state_is_waiting(const std::string& state) {
  const std::string base = base_state(state);
  return base == "PENDING" || base == "CONFIGURING" || base == "REQUEUED";
}

std::map<std::string, SlurmJobState> parse_squeue(const std::string& out) {
  std::map<std::string, SlurmJobState> jobs;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    const auto f = split(trim(line), '|');
    if (f.size() < 2 || trim(f[0]).empty()) continue;
    SlurmJobState s;
    s.state = base_state(f[1]);
    if (f.size() > 2) s.reason = trim(f[2]);
    if (f.size() > 3) s.work_dir = trim(f[3]);
    jobs[trim(f[0])] = s;
  }
  return jobs;
}

std::optional<SlurmJobState> parse_scontrol_job(const std::string& out) {
  const std::string line = trim(out);
  SlurmJobState s;
  s.state = base_state(scontrol_value(line, "JobState"));
  if (s.state.empty()) return std::nullopt;
  s.reason = scontrol_value(line, "Reason");
  s.exit_code = scontrol_value(line, "ExitCode");
  s.work_dir = scontrol_value(line, "WorkDir");
  return s;
}

std::optional<SlurmJobState> parse_sacct(const std::string& out) {
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    const auto f = split(trim(line), '|');
    if (f.empty() || trim(f[0]).empty()) continue;
    SlurmJobState s;
    s.state = base_state(f[0]);
    if (f.size() > 1) s.exit_code = trim(f[1]);
    if (f.size() > 2) s.reason = trim(f[2]);
    if (f.size() > 3) s.work_dir = trim(f[3]);
    return s;
  }
  return std::nullopt;
}

std::optional<std::string> SlurmClient::submit(const std::vector<std::string>& args,
                                               const std::string& script,
                                               std::string* error) const {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back(script);
  const CommandResult r = run_command(argv, timeout_);
  // --parsable prints "jobid" or "jobid;cluster".
  std::string id = trim(r.out.substr(0, r.out.find(';')));
  if (!r.ok() || id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    *error = "sbatch failed (exit " + std::to_string(r.exit_code) + "): " + trim(r.err + r.out);
    return std::nullopt;
  }
  return id;
}

std::optional<std::map<std::string, SlurmJobState>> SlurmClient::queue(std::string* error) const {
  const CommandResult r = run_command({"squeue", "-h", "--me", "-o", "%i|%T|%r|%Z"}, timeout_);
  if (!r.ok()) {
    *error = "squeue failed (exit " + std::to_string(r.exit_code) + "): " + trim(r.err);
    return std::nullopt;
  }
  return parse_squeue(r.out);
}

std::map<std::string, SlurmJobState> SlurmClient::find_by_name(const std::string& name) const {
  const CommandResult r =
      run_command({"squeue", "-h", "--me", "--name=" + name, "-o", "%i|%T|%r|%Z"}, timeout_);
  return r.ok() ? parse_squeue(r.out) : std::map<std::string, SlurmJobState>{};
}

std::optional<SlurmJobState> SlurmClient::job_state(const std::string& id) const {
  const CommandResult shown = run_command({"scontrol", "show", "job", "-o", id}, timeout_);
  if (shown.ok()) {
    if (auto s = parse_scontrol_job(shown.out)) return s;
  }
  const CommandResult acct = run_command(
      {"sacct", "-n", "-X", "-P", "-j", id, "-o", "State,ExitCode,Reason,WorkDir"}, timeout_);
  if (acct.ok()) return parse_sacct(acct.out);
  return std::nullopt;
}

bool SlurmClient::cancel(const std::string& id, std::string* error) const {
  const CommandResult r = run_command({"scancel", id}, timeout_);
  if (!r.ok()) *error = "scancel failed (exit " + std::to_string(r.exit_code) + "): " + trim(r.err);
  return r.ok();
}

}  // namespace repose::server
