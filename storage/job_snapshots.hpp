// JobSnapshots: the latest particle state (records.hpp's JobSnapshot) of each job, kept for the
// dashboard's picture of the bed: one row per job, replaced by every newer state, deleted with
// its job. Thread-safe: writes take the Database write lock, reads a reading connection.
#pragma once

#include <cstdint>
#include <optional>

#include "storage/database.hpp"
#include "storage/records.hpp"

namespace repose::storage {

class JobSnapshots {
 public:
  explicit JobSnapshots(Database& db) : db_(db) {}

  // Replaces job `job_id`'s snapshot with `snapshot` (one transaction). Throws
  // std::invalid_argument when the four arrays differ in length.
  void put(std::int64_t job_id, const JobSnapshot& snapshot);
  std::optional<JobSnapshot> latest(std::int64_t job_id);

 private:
  Database& db_;
};

}  // namespace repose::storage
