// The measured datasets' use cases (POST/GET/DELETE /v1/measurements, `dataset` of a diagnosis
// or a calibration): store one under its name (or replace the one stored), list, find and delete
// them. A dataset a stored model extension was found on is neither replaced nor deleted. The
// records are the store's, re-exported here for the adapters. Thread-safe as the App's store is.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "service/app.hpp"
#include "storage/measurement_datasets.hpp"

namespace repose::service {

using storage::DatasetRecord;

// Stores `record` (checked and parsed by the caller) under its name. Without `replace` a taken
// name is a kConflict; with it the stored dataset is replaced keeping its id (replaced = true)
// unless an extension references it (kConflict). Returns the record as stored.
struct StoredRecord {
  DatasetRecord record;
  bool replaced = false;
};
StoredRecord store_dataset(App& app, DatasetRecord record, bool replace);

std::vector<DatasetRecord> list_datasets(App& app);  // without bodies, oldest first
std::optional<DatasetRecord> find_dataset(App& app, const std::string& name);
// kNotFound (field name) when there is none, kConflict when an extension references it.
void delete_dataset(App& app, const std::string& name);

}  // namespace repose::service
