// `repose fit FAITHFUL.csv --bridge-from CHEAP.csv`: the bridged model of model/bridge.hpp from
// two results files (the cheap preset's, whose eq. 3 fit gives the shape, and the faithful
// preset's, which correct it), printed as `repose fit` prints a fit, with the correction's
// selection and the direct eq. 3 fit it was compared with; with --learning-curve, the held-out
// error of the bridge and of eq. 3 alone for each number of faithful runs. Writes to stdout.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace repose::cli {

struct BridgeArgs {
  std::string faithful_file;
  std::string cheap_file;
  bool json = false;
  std::string out;                          // also write the bridged model JSON here
  std::vector<std::size_t> learning_curve;  // faithful run counts (empty: no curve)
  int repeats = 20;
  unsigned long long seed = 1;
};

void run_fit_bridge(const BridgeArgs& args);

}  // namespace repose::cli
