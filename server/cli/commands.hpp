// The `repose` subcommands. Each add_* registers one subcommand on the CLI11 app; its callback
// runs the command and throws CLI::RuntimeError(exit_code) on failure after printing why.
#pragma once

#include <CLI/CLI.hpp>

namespace repose::cli {

void add_run_command(CLI::App& app);        // repose run [SPEC.json] --preset ...
void add_bench_command(CLI::App& app);      // repose bench --preset --steps --threads
void add_diagnose_command(CLI::App& app);   // repose diagnose MEASURED.csv
void add_fit_command(CLI::App& app);        // repose fit RESULTS.csv
void add_predict_command(CLI::App& app);    // repose predict --mu-s --mu-r --rpm
void add_calibrate_command(CLI::App& app);  // repose calibrate MEASURED.csv
void add_design_command(CLI::App& app);     // repose design --kind grid|sobol|lhs|adaptive
void add_serve_command(CLI::App& app);      // repose serve --db --host --port --workers

}  // namespace repose::cli
