// The SQLite schema as an ordered list of migrations. Migration i (1-based) brings the file from
// schema version i-1 to i; the version is kept in `PRAGMA user_version`. Append, never edit.
#pragma once

#include <string_view>
#include <vector>

#include "storage/sqlite.hpp"

namespace repose::storage {

// The SQL of every migration, oldest first.
const std::vector<std::string_view>& migrations();

// Applies the migrations the file lacks, each in its own transaction; returns the new version.
// Throws StorageError if the file is newer than this build knows.
int migrate(Connection& connection);

}  // namespace repose::storage
