// The diagnosis use case (GET /v1/diagnosis, POST /v1/model/extend): the residuals of measured
// data against a baseline model, the effects that model lacks, and the comparison with the
// model the preset serves. The data is a stored dataset (read by the adapter, which parses it)
// or a preset's stored results. Refused before any fit when too costly (diagnosis_limits.hpp).
// Thread-safe as the App's store and registry are; one diagnosis stops when opt.stop is set.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/assessment.hpp"
#include "model/diagnosis.hpp"
#include "model/measurements.hpp"
#include "service/app.hpp"

namespace repose::service {

// What a diagnosis reads: a stored dataset or a preset's stored results.
struct DiagnosisData {
  model::MeasurementSet set;
  std::string name;                        // the dataset's name, or "results:PRESET"
  std::optional<std::string> results;      // the preset whose results these are
  std::optional<std::int64_t> dataset_id;  // a stored dataset's id
  std::vector<std::int64_t> result_ids;    // the stored results read
};
// The stored results of `preset` as the data (kOutOfRange when there are none).
DiagnosisData results_data(App& app, const std::string& preset);

// The baselines a diagnosis may take the residuals from: current (the serving model held
// fixed), refit (the base form refit to the data), then the reference models.
std::vector<std::string> baseline_names();

// One diagnosis as asked, with the comparison with the serving model.
struct Diagnosis {
  DiagnosisData data;
  std::shared_ptr<const ActiveModel> serving;  // the preset's answering model, once
  model::DiagnosisOptions options;
  model::DiagnosisReport report;
  model::Assessment assessment;
};
// Checks the baseline (kOutOfRange), reads the data (`read`), refuses a diagnosis beyond the
// limits (kTooCostly) and runs it; bad data is kOutOfRange (field dataset) and a stop kCancelled.
Diagnosis diagnose(App& app, const std::string& preset, const std::string& baseline,
                   const model::DiagnosisOptions& opt, const std::function<DiagnosisData()>& read);

}  // namespace repose::service
