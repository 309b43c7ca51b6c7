// Runs an external command (sbatch, squeue, ...) and collects what it printed: argv is executed
// directly (no shell), found on PATH; the child starts with no signals blocked and only fds
// 0-2 open (stdin is /dev/null). Thread-safe: each call is independent.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace repose::server {

struct CommandResult {
  int exit_code = -1;  // the command's exit status; -1: could not start, or killed (timed out)
  std::string out;     // stdout
  std::string err;     // stderr, or why it could not run
  bool ok() const { return exit_code == 0; }
};

// Waits at most `timeout` for the command; past it, the command is killed (exit_code -1).
CommandResult run_command(const std::vector<std::string>& argv, std::chrono::milliseconds timeout);

}  // namespace repose::server
