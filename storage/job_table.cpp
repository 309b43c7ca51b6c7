#include "storage/job_table.hpp"

#include <vector>

#include "storage/database.hpp"

namespace repose::storage {
namespace {

// One edge of the job status machine: the statuses it leaves, the one it enters, and what else
// it resets (besides status and updated_at). Keyed by the status entered: every edge into a
// status resets the same columns.
struct Transition {
  JobStatus to;
  std::vector<JobStatus> from;
  std::string_view sets;
};

const std::vector<Transition>& transitions() {
  using S = JobStatus;
  static const std::vector<Transition> kTable = {
      {S::kRunning,
       {S::kQueued},
       "progress = 0, eta_s = NULL, phase = 'fill', started_at = $NOW, executor_ref = NULL"},
      {S::kDone,
       {S::kRunning},
       "progress = 1, eta_s = 0, phase = NULL, error = NULL, finished_at = $NOW"},
      {S::kFailed, {S::kRunning}, "eta_s = NULL, phase = NULL, finished_at = $NOW"},
      {S::kCancelled, {S::kQueued, S::kRunning}, "eta_s = NULL, phase = NULL, finished_at = $NOW"},
      {S::kQueued,
       {S::kRunning},
       "progress = 0, eta_s = NULL, phase = NULL, current_aor_deg = NULL, steady = 0, "
       "started_at = NULL, executor_ref = NULL"},
  };
  return kTable;
}

}  // namespace

std::string sql_status(JobStatus status) {
  std::string text(1, '\'');
  text += names::name_of(status);
  text += '\'';
  return text;
}

std::string move_sql(JobStatus to, std::string_view extra, std::string_view where) {
  for (const Transition& t : transitions()) {
    if (t.to != to) continue;
    std::string from;
    for (JobStatus s : t.from) {
      if (!from.empty()) from += ',';
      from += sql_status(s);
    }
    return sql_now("UPDATE jobs SET status = " + sql_status(to) + ", " + std::string(t.sets) +
                   std::string(extra) + ", updated_at = $NOW WHERE status IN (" + from + ") AND " +
                   std::string(where));
  }
  return {};  // every status has an edge into it but the first: unreachable
}

void move_job(Connection& db, std::int64_t id, JobStatus to, std::string_view extra,
              const std::string* text) {
  Statement q(db.handle(), move_sql(to, extra, "id = ?1"));
  q.bind(1, id);
  if (text) q.bind(2, *text);
  q.run();
}

JobRecord read_job(const Statement& q) {
  JobRecord j;
  j.id = q.column_int(0);
  j.request_json = q.column_text(1);
  j.spec_json = q.column_text(2);
  j.spec_hash = q.column_text(3);
  j.preset = q.column_text(4);
  j.status = names::parse<JobStatus>(q.column_text(5)).value_or(JobStatus::kFailed);
  j.progress = q.column_double(6);
  j.eta_s = q.column_optional_double(7);
  j.phase = q.column_text(8);
  j.current_aor_deg = q.column_optional_double(9);
  j.steady = q.column_int(10) != 0;
  j.attempts = static_cast<int>(q.column_int(11));
  j.error = q.column_text(12);
  j.cancel_requested = q.column_int(13) != 0;
  j.created_at = q.column_text(14);
  j.started_at = q.column_text(15);
  j.finished_at = q.column_text(16);
  j.updated_at = q.column_text(17);
  j.executor_ref = q.column_text(18);
  j.warm_start = q.column_int(19) != 0;
  j.label = q.column_text(20);
  return j;
}

std::optional<JobRecord> get_job_row(Connection& db, std::int64_t id) {
  Statement q(db.handle(), std::string("SELECT ") + kJobColumns + " FROM jobs WHERE id = ?1");
  q.bind(1, id);
  if (!q.step()) return std::nullopt;
  return read_job(q);
}

}  // namespace repose::storage
