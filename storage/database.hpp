// Database: the service's one SQLite file, its one writing connection and a few reading ones.
// Opening it sets WAL mode, FULL synchronous commits and foreign keys, then applies missing
// migrations (storage/schema.cpp). The table classes (JobQueue, Results, ModelVersions, Sweeps,
// MeasurementDatasets) reach the file only through with() (writes: serialised on the write
// lock, each one transaction) and read() (read-only statements on a reading connection: in WAL
// mode a reader sees the last commit and never waits for a writer, however long its
// transaction). Thread-safe: every member may be called from any thread.
#pragma once

#include <condition_variable>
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
  // lifts the cap. A write past it fails with storage::Full, exactly as on a full disk.
  void set_size_limit(std::int64_t bytes);

  // Runs fn(Connection&) on the writing connection, holding the write lock, and returns what it
  // returns. fn must not call back into any table class (the mutex is not recursive).
  template <class Fn>
  auto with(Fn&& fn) {
    std::lock_guard lock(mutex_);
    return fn(*db_);
  }

  // Runs fn(Connection&) on a reading connection (PRAGMA query_only: a write fails) without the
  // write lock, waiting only while all kReaders are in use, and returns what it returns.
  template <class Fn>
  auto read(Fn&& fn) {
    const Lease lease(*this);
    return fn(*lease.connection);
  }

  static constexpr int kReaders = 4;

 private:
  // One reading connection taken from readers_ for the lifetime of the lease.
  struct Lease {
    explicit Lease(Database& db);
    ~Lease();
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    Database& db;
    Connection* connection;
  };

  std::string path_;
  std::mutex mutex_;  // the write lock: guards db_ and every statement on it
  std::unique_ptr<Connection> db_;
  std::mutex readers_mutex_;  // guards idle_
  std::condition_variable reader_free_;
  std::vector<std::unique_ptr<Connection>> readers_;
  std::vector<Connection*> idle_;  // the readers no lease holds
  int schema_version_ = 0;
};

// `sql` with every "$NOW" replaced by SQLite's current UTC time as ISO-8601 text (what every
// created_at/updated_at column holds).
std::string sql_now(std::string_view sql);

// "[1,2,3]" and back: the id lists stored as JSON text (model_versions.result_ids_json).
std::string ids_to_json(const std::vector<std::int64_t>& ids);
std::vector<std::int64_t> ids_from_json(const std::string& text);

}  // namespace repose::storage
