// repose serve: the HTTP daemon (job queue, workers, refit on landing, predictions).
#include "server/cli/commands.hpp"
#include "server/daemon.hpp"

namespace repose::cli {

void add_serve_command(CLI::App& app) {
  auto options = std::make_shared<server::ServeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "serve",
      "Run the HTTP service: durable job queue on SQLite, engine workers, refit on landing, "
      "predictions. Stops cleanly on SIGTERM/SIGINT.");
  cmd->add_option("--db", options->db_path, "SQLite file (created with its folder)")
      ->capture_default_str();
  cmd->add_option("--host", options->host, "address to bind (non-loopback needs --token-file)")
      ->capture_default_str();
  cmd->add_option("--port", options->port, "TCP port (0: any free port, printed in the log)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--workers", options->workers,
                  "jobs run at once (default: cores / threads-per-job)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--threads-per-job", options->threads_per_job,
                  "OpenMP threads per job (default: min(cores, 4))")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--io-threads", options->io_threads, "HTTP threads (default: min(cores, 4))")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--token-file", options->token_file,
                  "file holding a bearer token required on every mutating request");
  cmd->add_option("--min-fit-results", options->min_fit_results,
                  "results of a preset needed before it is refitted (until then the paper "
                  "model, version 0, answers)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--bridge", options->bridges,
                  "presets answered by a bridge from a cheaper preset's fit until their own "
                  "results fit better, FAITHFUL=CHEAP,... (empty: none)")
      ->capture_default_str();
  cmd->add_option("--max-job-particle-steps", options->max_job_particle_steps,
                  "refuse jobs whose worst-case cost exceeds this many particle-steps "
                  "(a paper-preset run is about 3.7e10)")
      ->capture_default_str()
      ->check(CLI::Range(1e3, 1e16));
  cmd->add_option("--executor", options->executor,
                  "where jobs run: local (worker threads of this process) or slurm (one sbatch "
                  "job each; the daemon stays the only writer of its database)")
      ->capture_default_str()
      ->check(CLI::IsMember({"local", "slurm"}));
  cmd->add_option("--slurm-workdir", options->slurm_workdir,
                  "slurm: directory shared with the compute nodes for run directories and "
                  "settled beds (default: <db folder>/slurm)");
  cmd->add_option("--slurm-repose-path", options->slurm_repose_path,
                  "slurm: the repose binary as the compute nodes see it (default: this binary)");
  cmd->add_option("--slurm-partition", options->slurm_partition,
                  "slurm: sbatch --partition (default: the cluster's default)");
  cmd->add_option("--slurm-account", options->slurm_account, "slurm: sbatch --account");
  cmd->add_option("--slurm-time-limit", options->slurm_time_limit,
                  "slurm: sbatch --time per preset, PRESET=TIME,...")
      ->capture_default_str();
  cmd->add_option("--slurm-extra-args", options->slurm_extra_args,
                  "slurm: more sbatch arguments, split on whitespace (e.g. \"--qos=long "
                  "--mem=2G\")");
  cmd->add_option("--slurm-max-jobs", options->slurm_max_jobs,
                  "slurm: jobs submitted and unfinished at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--slurm-poll-s", options->slurm_poll_s,
                  "slurm: seconds between squeue polls (progress files are read as often)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  cmd->callback([options] {
    const int code = server::run_serve(*options);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace repose::cli
