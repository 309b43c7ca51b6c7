// The jobs table in SQL, shared by the job queue (job_queue.cpp) and the sweeps (sweeps.cpp): the
// status machine as one table of edges and the UPDATE each makes, a status's SQL literal, and the
// columns a JobRecord is read from. Functions of a Connection the caller holds (and, for writes,
// its lock and transaction); not thread-safe by themselves.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "storage/records.hpp"
#include "storage/sqlite.hpp"

namespace repose::storage {

// `status` as the SQL text literal the jobs table stores ('queued', ...).
std::string sql_status(JobStatus status);

// The UPDATE that moves the jobs matching `where` into `to` along its table edge, also setting
// `extra` (", col = value, ..." or empty). Parameters in `where` and `extra` are the caller's.
std::string move_sql(JobStatus to, std::string_view extra, std::string_view where);
// Moves job `id` (?1) into `to`; `text`, when given, is bound as ?2 of `extra`.
void move_job(Connection& db, std::int64_t id, JobStatus to, std::string_view extra = {},
              const std::string* text = nullptr);

// The columns read_job reads, in its order.
inline constexpr const char* kJobColumns =
    "id, request_json, spec_json, spec_hash, preset, status, progress, eta_s, phase, "
    "current_aor_deg, steady, "
    "attempts, error, cancel_requested, created_at, started_at, finished_at, updated_at, "
    "executor_ref, warm_start, label";

JobRecord read_job(const Statement& q);
std::optional<JobRecord> get_job_row(Connection& db, std::int64_t id);

}  // namespace repose::storage
