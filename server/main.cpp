// repose: one executable, one subcommand per task (serve, run, bench, fit, predict, ...).
#include <CLI/CLI.hpp>

#include <string>

#include "repose/version.hpp"
#include "server/cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Repose: rotating-drum DEM, a fitted dynamic angle-of-repose model, and a service that "
      "answers AoR predictions over HTTP."};
  app.set_version_flag("--version", std::string("repose ") + repose::kVersion);
  app.require_subcommand(1);
  repose::cli::add_run_command(app);
  repose::cli::add_bench_command(app);
  repose::cli::add_diagnose_command(app);
  repose::cli::add_fit_command(app);
  repose::cli::add_predict_command(app);
  repose::cli::add_calibrate_command(app);
  repose::cli::add_design_command(app);
  repose::cli::add_serve_command(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
