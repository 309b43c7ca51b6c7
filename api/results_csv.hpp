// The drum results / measurement CSV format read by `repose fit` and `repose calibrate`:
//   rpm or froude (one is required; both must agree), mu_s, mu_r, aor_deg,
//   optional aor_sd_deg (> 0), optional drum_diameter_m (> 0, default 0.14).
// Every other numeric column becomes a named covariate of each observation (drum_length_m,
// fill_fraction, humidity, ...); label columns (e.g. `source`) are ignored, and the identity
// columns of an export (seed, warm_start, spec_hash, engine_version) are read as text. For
// measurements (calibrate) mu_s and mu_r are optional. Errors are CsvError naming line, column and
// the allowed range. Stateless; thread-safe.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/csv_table.hpp"
#include "model/observation.hpp"

namespace repose::api {

enum class ResultsKind {
  kResults,       // mu_s and mu_r required (simulation results to fit)
  kMeasurements,  // mu_s and mu_r optional (experiments to calibrate against)
};

// The identity columns a results export adds to each row (api/result_identity.hpp), as written:
// empty cells (or no such columns) for a row without one. `rpm` is the rpm cell exactly as read
// (an observation keeps only its Froude number).
struct RowIdentity {
  std::string seed, warm_start, spec_hash, engine_version;
  std::optional<double> rpm;
};

// The identity columns of an export, in RowIdentity's order (api/result_identity.hpp): labels,
// never numbers or covariates, in every reader of the format.
inline constexpr const char* kIdentityColumns[] = {"seed", "warm_start", "spec_hash",
                                                   "engine_version"};

struct ResultsCsv {
  std::vector<model::Observation> observations;
  std::vector<RowIdentity> identities;  // one per observation
  std::vector<std::size_t> lines;       // source line of each observation
  bool has_sd = false;                  // aor_sd_deg given (else sd_deg = 1, unit weights)
  std::vector<std::string> covariates;  // names of the extra numeric columns
};

// Throws CsvError (also for a file with a header but no data rows).
ResultsCsv parse_results_csv(std::string_view text, ResultsKind kind = ResultsKind::kResults);

// The columns parse_results_csv reads for results and their allowed ranges, in words (for the API
// document).
std::string results_csv_format();

}  // namespace repose::api
