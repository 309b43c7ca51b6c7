// The one reader of AoR tables in CSV, for measured data (`repose calibrate`, `repose diagnose`,
// POST /v1/measurements) and simulated results (`repose fit`, `repose design`, POST
// /v1/results/import) alike: text::CsvTable reads the text (the model's columns declared
// numeric, the identity columns of a results export as labels), then measurements_from_columns
// (measurements.hpp) checks it, so a file is accepted or refused by the same rules whichever
// command or route reads it. Stateless; thread-safe.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/measurements.hpp"
#include "model/observation.hpp"
#include "text/csv_table.hpp"

namespace repose::model {

// The identity columns a results export adds to each row (api/result_identity.hpp): labels,
// never numbers or covariates, in every reader of the format.
inline constexpr const char* kIdentityColumns[] = {"seed", "warm_start", "spec_hash",
                                                   "engine_version"};

// Throws text::CsvError (text that is not UTF-8, a syntax error, a bad cell, no data rows) or
// MeasurementError (a missing column, a value out of its range, rpm and froude that disagree),
// both naming the line and the column.
MeasurementSet parse_measurements_csv(std::string_view text,
                                      const MeasurementDefaults& defaults = {});

enum class ResultsKind {
  kResults,       // mu_s and mu_r required (simulation results to fit)
  kMeasurements,  // mu_s and mu_r optional and not read (experiments to calibrate against)
};

// The identity columns of one row of a results export (api/result_identity.hpp), as written:
// empty cells (or no such columns) for a row without one. `rpm` is the rpm cell exactly as read
// (an observation keeps only its Froude number).
struct RowIdentity {
  std::string seed, warm_start, spec_hash, engine_version;
  std::optional<double> rpm;
};

// A results (or measurements) file as the fit, the design and the import read it.
struct ResultsCsv {
  std::vector<Observation> observations;
  std::vector<RowIdentity> identities;  // one per observation
  std::vector<std::size_t> lines;       // source line of each observation
  bool has_sd = false;                  // aor_sd_deg given (else sd_deg = 1, unit weights)
  std::vector<std::string> covariates;  // names of the extra numeric columns
};

// parse_measurements_csv's rules; for kResults a file without mu_s or mu_r is refused (naming the
// header), for kMeasurements their absence reads as 0. Throws as parse_measurements_csv does.
ResultsCsv parse_results_csv(std::string_view text, ResultsKind kind = ResultsKind::kResults);

// The columns the reader takes and their allowed ranges, in words (for the API document).
std::string measurements_csv_format();

}  // namespace repose::model
