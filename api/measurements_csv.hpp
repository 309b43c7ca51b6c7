// Measured-AoR CSV -> model::MeasurementSet for the closed loop (`repose diagnose`, POST
// /v1/measurements with text/csv): the generic CsvTable parse (model columns declared numeric),
// then model::measurements_from_columns for the checks. Numeric columns beyond the model's own
// become covariates; text columns are kept as labels. Stateless; thread-safe.
#pragma once

#include <string_view>

#include "api/csv_table.hpp"
#include "model/measurements.hpp"

namespace repose::api {

// Throws CsvError (syntax, non-numeric or non-finite cells, no data rows) or
// model::MeasurementError (missing required column, value out of range), both naming the line
// and column.
model::MeasurementSet parse_measurements_csv(std::string_view text,
                                             const model::MeasurementDefaults& defaults = {});

}  // namespace repose::api
