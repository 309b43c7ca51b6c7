// What the route handlers share: the store, the models answering predictions, the metrics, and
// hooks into the server (wake the workers, stop a running job, schedule a refit). The server owns
// every member; handlers only borrow them. Hooks may be empty (plain handler tests).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "api/metrics.hpp"
#include "service/executor_status.hpp"
#include "service/model_registry.hpp"
#include "storage/store.hpp"

namespace repose::api {

// About three paper-fidelity runs (each ~3.2e10), ~2.5 h on one core at 1.1e7 particle-steps/s.
inline constexpr double kDefaultMaxJobParticleSteps = 1e11;

struct ServiceHooks {
  std::function<void()> job_queued;                        // a job was committed as queued
  std::function<void(std::int64_t)> cancel_running;        // stop this running job now
  std::function<void(const std::string&)> results_landed;  // new results of a preset: refit
  std::function<std::size_t()> busy_workers;               // for /metrics
  std::function<service::ExecutorStatus()> executor_status;  // GET /v1/executor, /metrics
};

struct ServiceContext {
  storage::Store& store;
  service::ModelRegistry& models;
  Metrics& metrics;
  ServiceHooks hooks;
  std::string engine_version;  // stamped on every engine result
  // Jobs whose worst-case cost (engine::max_particle_steps) exceeds this are refused (422).
  double max_job_particle_steps = kDefaultMaxJobParticleSteps;
  int workers = 1;  // jobs run at once (for sweep ETAs)
};

}  // namespace repose::api
