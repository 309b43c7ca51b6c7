// CLI11 validators for the quantities of quantities/input_ranges.hpp, so a command-line flag
// refuses a value with the same range and the same message as the HTTP API and the job spec
// ("mu_s = 11 is outside the allowed range [0, 10]"). Stateless; thread-safe.
#pragma once

#include <CLI/CLI.hpp>

#include "quantities/input_ranges.hpp"

namespace repose::cli {

CLI::Validator in_range(const quantities::InputRange& q);

}  // namespace repose::cli
