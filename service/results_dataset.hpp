// A preset's stored simulation results as a measured dataset, so that the closed loop can
// diagnose the model against the simulations themselves (GET /v1/diagnosis?results=PRESET,
// POST /v1/model/extend {"results": PRESET}). Columns: rpm, mu_s, mu_r, aor_deg (the steady
// mean), drum_diameter_m, and aor_sd_deg (each result's fitting sd, model::fit_sd_deg). Reads on a
// reading connection; thread-safe as the Store is.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/measurements.hpp"
#include "storage/store.hpp"

namespace repose::service {

struct ResultsDataset {
  model::MeasurementSet set;
  std::vector<std::int64_t> result_ids;  // the stored results, in the set's row order
};

// Throws Error kOutOfRange when the preset has no stored results (the value is valid; the store
// has nothing to diagnose).
ResultsDataset results_dataset(storage::Store& store, const std::string& preset);

}  // namespace repose::service
