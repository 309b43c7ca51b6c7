// The daemon behind `repose serve`: opens the store (recovering jobs a crash left running), builds
// the router, starts the HTTP server, the job dispatcher (with the local or the Slurm executor)
// and the refit loop, and runs until SIGTERM or SIGINT. Then it stops accepting, lets local jobs
// stop at a clean point (back to queued; Slurm jobs go on, and the next start re-attaches to
// them) and returns 0. Call from the main thread before any other thread is started.
#pragma once

#include <cstdint>
#include <string>

#include "api/metrics.hpp"
#include "api/router.hpp"
#include "service/app.hpp"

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
  // Presets bridged from a cheaper one's fit (service/refit/refit_loop.hpp), FAITHFUL=CHEAP,...
  std::string bridges = "quick=coarse";
  bool log_requests = true;
  double max_job_particle_steps = service::kDefaultMaxJobParticleSteps;
  std::string executor = "local";  // local | slurm
  // --executor slurm (server/executor/slurm_executor.hpp): empty workdir is <db folder>/slurm,
  // empty repose path is this binary's own path.
  std::string slurm_workdir;
  std::string slurm_repose_path;
  std::string slurm_partition;
  std::string slurm_account;
  std::string slurm_time_limit = "tiny=00:30:00,coarse=01:00:00,quick=04:00:00,paper=3-00:00:00";
  std::string slurm_extra_args;  // split on whitespace
  int slurm_max_jobs = 64;
  double slurm_poll_s = 2.0;
};

// Every route of the HTTP API (jobs, sweeps, results, model, predict, system) over `app`.
void build_router(api::Router& router, service::App& app, api::Metrics& metrics);

// Returns the process exit code; prints why to stderr on failure.
int run_serve(ServeOptions options);

}  // namespace repose::server
