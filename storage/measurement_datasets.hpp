// MeasurementDatasets: named measured datasets (arbitrary columns, kept as posted) and the model
// extensions the closed loop found on them (tables of migration 2, storage/schema.cpp).
// Every write is one transaction. Thread-safe: writes take the Database write lock, reads a
// reading connection.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "storage/records.hpp"
#include "storage/database.hpp"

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

// What replace() and remove() did: kReferenced when a stored model extension was found on the
// dataset (its provenance would lie), kNotFound when remove() finds no dataset of that name.
enum class DatasetChange { kCreated, kReplaced, kRemoved, kNotFound, kReferenced };

class MeasurementDatasets {
 public:
  explicit MeasurementDatasets(Database& db) : db_(db) {}

  // Inserts a dataset; returns nullopt (and stores nothing) when the name is taken.
  std::optional<DatasetRecord> insert(DatasetRecord record);
  // Stores the dataset under its name, in place of (and keeping the id of) one stored already,
  // unless a model extension references that one; fills in `record`'s id and created_at.
  DatasetChange replace(DatasetRecord* record);
  // Deletes the named dataset unless a model extension references it.
  DatasetChange remove(const std::string& name);
  std::optional<DatasetRecord> get(const std::string& name);
  std::vector<DatasetRecord> list();  // without bodies, oldest first

  // The extended model as a new model version and the extension that records its before/after
  // figures, in one transaction; fills in both ids and returns the extension.
  ExtensionRecord insert_extension(ModelVersionRecord* version, ExtensionRecord extension);
  std::vector<ExtensionRecord> list_extensions(std::int64_t dataset_id);

 private:
  Database& db_;
};

}  // namespace repose::storage
