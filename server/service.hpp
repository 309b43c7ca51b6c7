// The daemon behind `repose serve`: opens the store (recovering jobs a crash left running), builds
// the router, starts the HTTP server, the job dispatcher (with the local executor) and the refit
// loop, and runs until SIGTERM or SIGINT. Then it stops accepting, lets running jobs stop at a
// clean point (back to queued) and returns 0. Call from the main thread before any other thread
// is started.
#pragma once

#include <cstdint>
#include <string>

#include "api/router.hpp"
#include "api/service_context.hpp"

namespace repose::server {

struct ServeOptions {
  std::string db_path = "./var/repose.db";
  std::string host = "127.0.0.1";
  std::uint16_t port = 8080;  // 0: any free port (the log line names it)
  int workers = 0;            // 0: cores / threads_per_job
  int threads_per_job = 0;    // 0: min(cores, 4)
  int io_threads = 0;         // 0: min(cores, 4)
  std::string token_file;     // bearer token required on mutating requests when set
  int min_fit_results = 8;    // results of a preset needed before its first refit
  bool log_requests = true;
  double max_job_particle_steps = api::kDefaultMaxJobParticleSteps;
};

// Every route of the service (jobs, sweeps, results, model, predict, system).
void build_router(api::Router& router, api::ServiceContext& context);

// Returns the process exit code; prints why to stderr on failure.
int run_serve(ServeOptions options);

}  // namespace repose::server
