// The application: what every use case of service/ works on (the store, the models answering
// predictions, hooks into the daemon, and the server's limits). The daemon (server/daemon.cpp)
// owns every member and builds one App; the HTTP adapter (api/) and the use cases borrow it.
// Hooks may be empty (plain tests). Thread-safe as its members are.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "service/executor_status.hpp"
#include "service/model_registry.hpp"
#include "storage/store.hpp"

namespace repose::service {

// About three paper-fidelity runs (each ~3.2e10), ~2.5 h on one core at 1.1e7 particle-steps/s.
inline constexpr double kDefaultMaxJobParticleSteps = 1e11;

struct Hooks {
  std::function<void()> job_queued;                        // a job was committed as queued
  std::function<void(std::int64_t)> cancel_running;        // stop this running job now
  std::function<void(const std::string&)> results_landed;  // new results of a preset: refit
  std::function<std::size_t()> busy_workers;               // jobs running now
  std::function<ExecutorStatus()> executor_status;         // where jobs run
};

struct App {
  storage::Store& store;
  ModelRegistry& models;
  Hooks hooks;
  std::string engine_version;  // stamped on every engine result
  // Jobs whose worst-case cost (engine::max_particle_steps) exceeds this are refused (too costly).
  double max_job_particle_steps = kDefaultMaxJobParticleSteps;
  int workers = 1;  // jobs run at once (for sweep ETAs)
};

}  // namespace repose::service
