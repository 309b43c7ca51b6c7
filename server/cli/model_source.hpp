// Disk access shared by the model subcommands (fit, predict, calibrate, design): reading a text
// file whole, and resolving `--model NAME|FILE` to a Model (a reference model name, or a JSON
// file written by `repose fit --json` / `--out`). Throws std::runtime_error with the reason.
#pragma once

#include <string>

#include "model/fitted_model.hpp"

namespace repose::cli {

std::string read_text_file(const std::string& path);

// "paper", "paper-table4", or a path to a model JSON file.
model::Model load_model(const std::string& name_or_file);

}  // namespace repose::cli
