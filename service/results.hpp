// The stored results' use cases: list a preset's results (or every preset's), and import runs
// and results made elsewhere in one transaction (a run exported with its identity comes back as
// its done job; any other row as a plain result), scheduling a refit of the preset when any
// landed. Thread-safe as the App's store and hooks are.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "service/app.hpp"
#include "storage/job_queue.hpp"
#include "storage/records.hpp"

namespace repose::service {

using storage::ResultRecord;
using RestoredRun = storage::JobQueue::Restored;  // a done job and its result, or a plain result

// One page of results (of `preset`, or of all when empty), oldest first, after skipping `offset`
// or only those newer than result `after_id` (a cursor), and how many there are in all.
// next_after_id: the cursor of the next page (the last result's id), none when this is the last.
struct ResultPage {
  std::vector<ResultRecord> results;
  std::int64_t total = 0;
  std::optional<std::int64_t> next_after_id;
};
ResultPage list_results(App& app, const std::string& preset, std::int64_t limit,
                        std::int64_t offset, std::optional<std::int64_t> after_id = std::nullopt);

// How many results of `preset` (of all presets when empty) are stored.
std::int64_t count_results(App& app, const std::string& preset);

// What an import stored: the new result ids, how many of the `restorable` runs came back as done
// jobs and how many were already there (skipped).
struct Imported {
  std::vector<std::int64_t> ids;
  std::size_t restored_jobs = 0;
  std::size_t already_present = 0;
};
// Stores `restorable` (each with its job) then `plain` (results without a job) in one
// transaction; every row or none.
Imported import_results(App& app, const std::string& preset, std::vector<RestoredRun> restorable,
                        std::vector<ResultRecord> plain);

}  // namespace repose::service
