// The `repose` subcommands. Each add_* registers one subcommand on the CLI11 app; its callback
// runs the command and throws CLI::RuntimeError(exit_code) on failure after printing why.
#pragma once

#include <CLI/CLI.hpp>

namespace repose::cli {

}  // namespace repose::cli
