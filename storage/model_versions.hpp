// ModelVersions: every model a preset has answered predictions with, one row per version (ids
// grow; a row never changes). Written by service::publish_model only, read at start-up, for the
// version history and for predictions pinned to a version.
// Thread-safe: writes take the Database write lock, reads a reading connection.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "storage/database.hpp"
#include "storage/records.hpp"

namespace repose::storage {

class ModelVersions {
 public:
  explicit ModelVersions(Database& db) : db_(db) {}

  // Stores the version in one transaction; returns it with id and fitted_at filled in.
  ModelVersionRecord insert(ModelVersionRecord record);
  std::vector<ModelVersionRecord> list(const std::string& preset);  // oldest first; "" all
  std::optional<ModelVersionRecord> latest(const std::string& preset);
  std::optional<ModelVersionRecord> get(std::int64_t id);

 private:
  Database& db_;
};

// Inserts one row on a connection whose lock and transaction the caller holds (a closed-loop
// extension stores its model version and its own record together); fills in id and fitted_at.
void insert_model_version_row(Connection& db, ModelVersionRecord* record);

}  // namespace repose::storage
