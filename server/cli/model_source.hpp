// Disk access shared by the model subcommands (fit, predict, calibrate, design): reading a text
// file whole, and resolving `--model NAME|FILE` to a Model (a reference model name, or a JSON
// file written by `repose fit --json` / `--out` or saved from GET /v1/model, or that route's URL
// on a running service). Throws std::runtime_error with the reason.
#pragma once

#include <string>

#include "model/fitted_model.hpp"

namespace repose::cli {

std::string read_text_file(const std::string& path);

// "paper", "paper-table4", a path to a model JSON file, or an http:// URL answering one
// (http://HOST:PORT/v1/model?preset=P, optionally &model_version=N: the model the service serves).
model::Model load_model(const std::string& name_or_file);

}  // namespace repose::cli
