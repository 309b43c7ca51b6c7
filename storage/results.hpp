// Results: the steady-state AoR results, one per finished engine job or imported row. Rows are
// never changed once written; fits read them by preset (fidelities never mix).
// Thread-safe: writes take the Database's write lock, reads a reading connection (never waiting
// for a write).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "storage/database.hpp"
#include "storage/records.hpp"

namespace repose::storage {

// What a fit reads of one result: its id and the stored numbers its observation is made of (rpm,
// drum diameter in m, frictions, mean AoR, the error of that mean when stored and the series'
// std, in deg; model::fit_sd_deg decides the sd it is fitted with).
struct FitRow {
  std::int64_t id = 0;
  double rpm = 0, drum_diameter_m = 0, mu_s = 0, mu_r = 0, aor_mean_deg = 0;
  std::optional<double> aor_sd_deg;
  double aor_std_deg = 0;
};

class Results {
 public:
  explicit Results(Database& db) : db_(db) {}

  std::int64_t insert(const ResultRecord& result);  // an imported result (job_id empty)
  // All or none, in one transaction with one prepared statement (100 000 rows: well under 1 s).
  std::vector<std::int64_t> insert_all(const std::vector<ResultRecord>& results);
  std::optional<ResultRecord> for_job(std::int64_t job_id);
  // Oldest first; preset filter optional (empty string: all); with after_id only the results
  // newer than it (a cursor).
  std::vector<ResultRecord> list(const std::string& preset, std::int64_t limit,
                                 std::int64_t offset,
                                 std::optional<std::int64_t> after_id = std::nullopt);
  std::int64_t count(const std::string& preset);
  // Every result of a preset, oldest first, as the refit reads them: only the columns a fit needs
  // (200 000 rows in a fraction of a second; writes go on meanwhile).
  std::vector<FitRow> fit_rows(const std::string& preset);

 private:
  Database& db_;
};

// Inserts result rows with one prepared statement on a connection whose write lock (and
// transaction) the caller holds. Not thread-safe: used by one caller inside with().
class ResultInserter {
 public:
  explicit ResultInserter(Connection& db);
  std::int64_t insert(const ResultRecord& result);  // the new row's id

 private:
  Connection& db_;
  Statement q_;
};

// Inserts one row on a connection whose lock (and transaction) the caller holds: for the job
// queue, which stores a finished job's result in the transaction that marks it done.
std::int64_t insert_result_row(Connection& db, const ResultRecord& result);

}  // namespace repose::storage
