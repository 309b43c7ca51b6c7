// Results: the steady-state AoR results, one per finished engine job or imported row. Rows are
// never changed once written; fits read them by preset (fidelities never mix).
// Thread-safe: every call takes the Database lock for its statements.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "storage/database.hpp"
#include "storage/records.hpp"

namespace repose::storage {

class Results {
 public:
  explicit Results(Database& db) : db_(db) {}

  std::int64_t insert(const ResultRecord& result);  // an imported result (job_id empty)
  std::vector<std::int64_t> insert_all(const std::vector<ResultRecord>& results);  // one txn
  std::optional<ResultRecord> for_job(std::int64_t job_id);
  // Oldest first; preset filter optional (empty string: all).
  std::vector<ResultRecord> list(const std::string& preset, std::int64_t limit,
                                 std::int64_t offset);
  std::int64_t count(const std::string& preset);

 private:
  Database& db_;
};

// Inserts one row on a connection whose lock (and transaction) the caller holds: for the job
// queue, which stores a finished job's result in the transaction that marks it done.
std::int64_t insert_result_row(Connection& db, const ResultRecord& result);

}  // namespace repose::storage
