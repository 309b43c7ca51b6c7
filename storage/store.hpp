// Store: the service's durable state in one SQLite file, as one object per table group that all
// share the file's Database (one writing connection, a few reading ones): the job queue, results,
// model versions, sweeps, measurement datasets and the jobs' latest particle snapshots. Every
// write is one transaction; a call returns after its commit. Thread-safe: every member may be
// used from any thread (writes are serialised on the Database's write lock, each a few statements
// well under a millisecond, a 100 000-row import a fraction of a second; reads never wait for
// them).
#pragma once

#include <cstdint>
#include <string>

#include "storage/database.hpp"
#include "storage/job_queue.hpp"
#include "storage/job_snapshots.hpp"
#include "storage/measurement_datasets.hpp"
#include "storage/model_versions.hpp"
#include "storage/results.hpp"
#include "storage/sweeps.hpp"

namespace repose::storage {

class Store {
 public:
  // Opens or creates the file (its folder must exist) and applies missing migrations.
  explicit Store(const std::string& path)
      : db_(path),
        jobs_(db_),
        results_(db_),
        models_(db_),
        sweeps_(db_),
        datasets_(db_),
        snapshots_(db_) {}
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  int schema_version() const { return db_.schema_version(); }
  const std::string& path() const { return db_.path(); }
  void set_size_limit(std::int64_t bytes) { db_.set_size_limit(bytes); }

  JobQueue& jobs() { return jobs_; }
  Results& results() { return results_; }
  ModelVersions& model_versions() { return models_; }
  Sweeps& sweeps() { return sweeps_; }
  MeasurementDatasets& datasets() { return datasets_; }
  JobSnapshots& snapshots() { return snapshots_; }

 private:
  Database db_;
  JobQueue jobs_;
  Results results_;
  ModelVersions models_;
  Sweeps sweeps_;
  MeasurementDatasets datasets_;
  JobSnapshots snapshots_;
};

}  // namespace repose::storage
