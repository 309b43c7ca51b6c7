// What `repose run` prints of a finished run (the run-result document, spec/run_result.hpp):
// the steady mean AoR with its spread labelled for what it is (the series' standard deviation
// beside the mean's standard error, from the window's autocorrelation time), and the run's size
// and speed to a few significant digits, each with its unit. Pure function; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace repose::cli {

// Two lines, e.g.
//   AoR 37.92 deg, the mean over 2.01-5.00 s (steady): std of the series 2.7 deg, standard
//   error of the mean 0.31 deg (autocorrelation time 0.062 s, about 76 independent samples)
//   229 particles, 76680 rotation steps of 39.1 us (3.00 s of rotation in 12.3 s wall),
//   1.43e+06 particle-steps/s, bulk density 368 kg/m^3
std::string run_summary_text(const nlohmann::json& result);

}  // namespace repose::cli
