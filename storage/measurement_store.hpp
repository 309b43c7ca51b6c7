// MeasurementStore: named measured datasets (arbitrary columns, kept as posted) and the model
// extensions the closed loop found on them, in the service's SQLite file (tables of migration 2,
// storage/schema.cpp). It opens its own connection to a file the Store has already migrated.
// Every write is one transaction. Thread-safe: calls are serialised on the connection.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "storage/records.hpp"
#include "storage/sqlite.hpp"

namespace repose::storage {

struct DatasetRecord {
  std::int64_t id = 0;
  std::string name;
  std::string format;  // "csv" | "json"
  std::string body;    // the dataset as posted
  std::int64_t n = 0;
  std::string columns_json;
  std::string created_at;
};

struct ExtensionRecord {
  std::int64_t id = 0;
  std::int64_t dataset_id = 0;
  std::string baseline;
  std::string term;
  std::optional<std::int64_t> model_version_id;
  std::string before_json, after_json, diagnosis_json;
  std::string created_at;
};

class MeasurementStore {
 public:
  explicit MeasurementStore(const std::string& path);

  // Inserts a dataset; returns nullopt (and stores nothing) when the name is taken.
  std::optional<DatasetRecord> insert_dataset(DatasetRecord record);
  std::optional<DatasetRecord> get_dataset(const std::string& name);
  std::vector<DatasetRecord> list_datasets();  // without bodies, oldest first

  // The extended model as a new model version and the extension that records its before/after
  // figures, in one transaction; fills in both ids and returns the extension.
  ExtensionRecord insert_extension(ModelVersionRecord* version, ExtensionRecord extension);
  std::vector<ExtensionRecord> list_extensions(std::int64_t dataset_id);

 private:
  std::mutex mutex_;
  std::unique_ptr<Connection> db_;
};

}  // namespace repose::storage
