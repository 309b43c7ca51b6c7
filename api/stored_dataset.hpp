// A measured dataset as the service stores it (POST /v1/measurements) and reads it back for a
// diagnosis, an extension or a calibration: the JSON body's fields (rows, and the values of
// mu_s, mu_r and drum_diameter_m for every row without such a column), the parse of a stored
// CSV or JSON body into model::MeasurementSet, and the lookup by name. Stateless; thread-safe.
#pragma once

#include <string>

#include "api/param_doc.hpp"
#include "model/measurements.hpp"
#include "service/datasets.hpp"

namespace repose::api {

// Values for every row when the data has no such column (JSON bodies).
const ParamDoc& default_mu_s_field();
const ParamDoc& default_mu_r_field();
const ParamDoc& default_diameter_field();

// Parses a stored or posted dataset ("csv" or "json"); bad input becomes a 400 (bad_csv naming
// line and column, or bad_measurements).
model::MeasurementSet parse_dataset(const std::string& format, const std::string& body);

struct StoredDataset {
  service::DatasetRecord record;
  model::MeasurementSet set;  // named as the record
};

// The stored dataset `name`, parsed; 404 naming `field` (what names the dataset in the request:
// the `dataset` parameter, or a path's {name}) when there is none.
StoredDataset load_dataset(service::App& app, const std::string& name,
                           const char* field = "dataset");

}  // namespace repose::api
