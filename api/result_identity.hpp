// The identity a results export carries beside each row, so that importing the export into
// another database restores each engine run as a done job, and a study posted again there runs
// only what is missing: the fill seed, the job's warm_start flag, the hash of the resolved spec
// (which includes the engine version) and the engine version. Stateless; thread-safe.
#pragma once

#include <optional>
#include <string>

#include "model/measurements_csv.hpp"
#include "service/results.hpp"  // the result and restored-run records

namespace repose::api {

// The identity columns, in the order the export appends them after its other columns.
inline constexpr const char* kIdentityCsvHeader = "seed,warm_start,spec_hash,engine_version";

// The identity cells of result `r` (no leading comma): seed, warm_start and spec_hash are empty
// for an imported row that had no job of its own.
std::string identity_csv_cells(const storage::ResultRecord& r);

// A row read back with its identity, as the job it came from, or why it cannot be one.
struct RestoredRun {
  std::optional<storage::JobQueue::Restored> run;
  std::string why_not;  // when run is empty: what differs (e.g. another engine version)
};

// Re-resolves the spec of an exported row (its preset, mu_s, mu_r, exact rpm, drum diameter,
// seed and warm_start) on this server and checks its hash against the row's: only a row whose
// spec resolves to the same hash here is restored as that job. `result` is the row as a plain
// imported result; the restored result keeps its figures and takes the row's engine version.
RestoredRun restore_run(const std::string& preset, const model::RowIdentity& identity,
                        storage::ResultRecord result);

}  // namespace repose::api
