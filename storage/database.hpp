// Database: the service's one SQLite file and the lock every table class shares. Opening it sets
// WAL mode, FULL synchronous commits and foreign keys, then applies missing migrations
// (storage/schema.cpp). The table classes (JobQueue, Results, ModelVersions, Sweeps,
// MeasurementDatasets) reach the connection only through with(), so all statements on the file
// are serialised on this one mutex; a call that writes runs one transaction inside with().
// Thread-safe: every member may be called from any thread.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "storage/sqlite.hpp"

namespace repose::storage {

class Database {
 public:
  // Opens or creates the file (its folder must exist) and applies missing migrations.
  explicit Database(const std::string& path);

  int schema_version() const { return schema_version_; }
  const std::string& path() const { return path_; }
  // Caps the file at about `bytes` (PRAGMA max_page_count; never below its current size); 0
  // lifts the cap. A write past it fails with SQLITE_FULL, exactly as on a full disk.
  void set_size_limit(std::int64_t bytes);

  // Runs fn(Connection&) holding the lock and returns what it returns. fn must not call back
  // into any table class (the mutex is not recursive).
  template <class Fn>
  auto with(Fn&& fn) {
    std::lock_guard lock(mutex_);
    return fn(*db_);
  }

 private:
  std::string path_;
  std::mutex mutex_;  // guards db_ and every statement on it
  std::unique_ptr<Connection> db_;
  int schema_version_ = 0;
};

// `sql` with every "$NOW" replaced by SQLite's current UTC time as ISO-8601 text (what every
// created_at/updated_at column holds).
std::string sql_now(std::string_view sql);

// "[1,2,3]" and back: the id lists stored as JSON text (model_versions.result_ids_json).
std::string ids_to_json(const std::vector<std::int64_t>& ids);
std::vector<std::int64_t> ids_from_json(const std::string& text);

}  // namespace repose::storage
