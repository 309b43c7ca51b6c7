// JSON views of stored jobs, results and series, shared by the job, sweep and result routes.
// Stateless functions; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "storage/records.hpp"

namespace repose::api {

nlohmann::json result_to_json(const storage::ResultRecord& result);
// The job with its spec; `result` is added when given (done jobs).
nlohmann::json job_to_json(const storage::JobRecord& job,
                           const std::optional<storage::ResultRecord>& result);
nlohmann::json series_to_json(const storage::Series& series);
std::string series_to_csv(const storage::Series& series);
// True when the Accept header asks for CSV.
bool wants_csv(const std::string& accept);

}  // namespace repose::api
