// JSON views of stored jobs, results, series and particle snapshots, shared by the job, sweep and
// result routes. Stateless functions; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "service/jobs.hpp"  // the job and result records

namespace repose::api {

nlohmann::json result_to_json(const storage::ResultRecord& result);
// The job with its spec; `result` is added when given (done jobs).
nlohmann::json job_to_json(const storage::JobRecord& job,
                           const std::optional<storage::ResultRecord>& result);
nlohmann::json series_to_json(const storage::Series& series);
// {"t_s", "drum_diameter_m", "n_particles", "particles": {"x_m", "z_m", "radius_m",
// "speed_m_s"}}: each float written with the fewest digits that read back to it; no snapshot
// yet is t_s and drum_diameter_m null with empty arrays.
nlohmann::json snapshot_to_json(const std::optional<storage::JobSnapshot>& snapshot);
std::string series_to_csv(const storage::Series& series);
// True when the Accept header asks for CSV.
bool wants_csv(const std::string& accept);

}  // namespace repose::api
