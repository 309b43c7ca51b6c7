// repose: one executable, one subcommand per task (serve, run, bench, fit, predict, ...).
//
// Exit status, the same for every subcommand: 0 done; 1 the command ran and its answer is a
// failure (a run ended unstable, no speed reaches the target AoR, a file cannot be written); 2 the
// input was refused (a flag out of its range, a missing or malformed file or --model URL, an
// unknown subcommand). Every message goes to stderr as "repose SUB: ...".
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

#include "repose/version.hpp"
#include "server/cli/commands.hpp"

namespace {

// "repose SUB" for the subcommand being parsed when an error came, else "repose".
std::string prefix(const CLI::App& app) {
  const auto subs = app.get_subcommands();
  return subs.empty() ? std::string("repose") : "repose " + subs.front()->get_name();
}

}  // namespace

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
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // the command said what went wrong
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << prefix(app) << ": " << e.what() << " (--help lists the options)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << prefix(app) << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
