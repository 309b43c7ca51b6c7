// Routes of the steady-state results: GET /v1/results (JSON, or CSV in the `repose fit` format
// with Accept: text/csv) and POST /v1/results/import (a CSV in that format, computed elsewhere,
// tagged with its source and the preset/fidelity it belongs to).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "api/router.hpp"
#include "service/app.hpp"

namespace repose::api {

// The most rows one POST /v1/results/import stores (422 too_many_rows beyond). A 1 MiB body holds
// at most about 130 000 of the shortest rows; 100 000 store in well under a second.
inline constexpr std::int64_t kMaxImportRows = 100000;

void add_result_routes(Router& router, service::App& context);

// The results as CSV readable by `repose fit` (rpm, mu_s, mu_r, aor_deg, aor_sd_deg,
// drum_diameter_m; source and preset as labels).
std::string results_to_csv(const std::vector<storage::ResultRecord>& results);

}  // namespace repose::api
