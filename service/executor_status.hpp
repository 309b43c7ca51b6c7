// ExecutorStatus: what the daemon's executor is and does (local threads or a Slurm cluster), as
// GET /v1/executor and /metrics show it. A plain value; copy freely.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace repose::service {

struct ExecutorStatus {
  std::string kind;                                         // "local" | "slurm"
  std::vector<std::pair<std::string, std::string>> config;  // its settings, by flag name
  std::int64_t submitted = 0;  // jobs handed to it since the daemon started (Slurm: sbatch calls)
  std::int64_t running = 0;    // its unfinished jobs that run now
  std::int64_t pending = 0;    // its unfinished jobs waiting for resources (Slurm: PENDING)
};

}  // namespace repose::service
