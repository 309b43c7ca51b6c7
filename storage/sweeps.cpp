#include "storage/sweeps.hpp"

#include "storage/job_queue.hpp"
#include "storage/job_table.hpp"

namespace repose::storage {
namespace {

// Sweep `id` with its job ids, on a connection the caller holds.
std::optional<SweepRecord> get_sweep_row(Connection& db, std::int64_t id) {
  Statement q(db.handle(), "SELECT id, kind, request_json, created_at FROM sweeps WHERE id = ?1");
  q.bind(1, id);
  if (!q.step()) return std::nullopt;
  SweepRecord s;
  s.id = q.column_int(0);
  s.kind = q.column_text(1);
  s.request_json = q.column_text(2);
  s.created_at = q.column_text(3);
  Statement j(db.handle(), "SELECT job_id FROM sweep_jobs WHERE sweep_id = ?1 ORDER BY job_id");
  j.bind(1, id);
  while (j.step()) s.job_ids.push_back(j.column_int(0));
  return s;
}

}  // namespace

SweepRecord Sweeps::create(const std::string& kind, const std::string& request_json,
                           const std::vector<NewJob>& jobs, bool force) {
  return create(kind, request_json, jobs, force, nullptr).sweep;
}

Sweeps::Created Sweeps::create(const std::string& kind, const std::string& request_json,
                               const std::vector<NewJob>& jobs, bool force,
                               const IdempotencyKey* key) {
  return db_.with([&](Connection& db) {
    Transaction tx(db);
    if (key) {
      const KeyFound found = find_key(db, *key);
      if (found.match != KeyMatch::kNew) {
        Created seen{{}, found.match};
        if (found.match == KeyMatch::kSame)
          seen.sweep = get_sweep_row(db, found.target_id).value_or(SweepRecord{});
        tx.commit();  // the keys forgotten
        return seen;
      }
    }
    Statement q(db.handle(), sql_now("INSERT INTO sweeps (kind, request_json, created_at) VALUES "
                                     "(?1, ?2, $NOW)"));
    q.bind(1, kind).bind(2, request_json);
    q.run();
    SweepRecord sweep;
    sweep.id = db.last_insert_rowid();
    sweep.kind = kind;
    sweep.request_json = request_json;
    Statement link(db.handle(),
                   "INSERT OR IGNORE INTO sweep_jobs (sweep_id, job_id) VALUES (?1, ?2)");
    for (const NewJob& job : jobs) {
      const JobQueue::Inserted ins = insert_job_row(db, job, force);
      link.reset();
      link.bind(1, sweep.id).bind(2, ins.job.id);
      link.run();
      sweep.job_ids.push_back(ins.job.id);
    }
    {
      Statement t(db.handle(), "SELECT created_at FROM sweeps WHERE id = ?1");
      t.bind(1, sweep.id);
      if (t.step()) sweep.created_at = t.column_text(0);
    }
    if (key) remember_key(db, *key, sweep.id);
    tx.commit();
    return Created{sweep, KeyMatch::kNew};
  });
}

std::optional<SweepRecord> Sweeps::get(std::int64_t id) {
  return db_.read([&](Connection& db) { return get_sweep_row(db, id); });
}

std::vector<SweepRecord> Sweeps::list_newest(std::int64_t limit) {
  return db_.read([&](Connection& db) {
    Statement q(db.handle(),
                "SELECT id, kind, request_json, created_at FROM sweeps ORDER BY id DESC LIMIT ?1");
    q.bind(1, limit);
    std::vector<SweepRecord> out;
    while (q.step()) {
      SweepRecord s;
      s.id = q.column_int(0);
      s.kind = q.column_text(1);
      s.request_json = q.column_text(2);
      s.created_at = q.column_text(3);
      out.push_back(std::move(s));
    }
    return out;
  });
}

std::int64_t Sweeps::count() {
  return db_.read([&](Connection& db) {
    Statement q(db.handle(), "SELECT COUNT(*) FROM sweeps");
    return q.step() ? q.column_int(0) : std::int64_t{0};
  });
}

std::map<JobStatus, std::int64_t> Sweeps::count_jobs_by_status(std::int64_t sweep_id) {
  return db_.read([&](Connection& db) {
    std::map<JobStatus, std::int64_t> out;
    for (JobStatus s : names::all_values<JobStatus>()) out[s] = 0;
    Statement q(db.handle(),
                "SELECT j.status, COUNT(*) FROM sweep_jobs s JOIN jobs j ON j.id = s.job_id WHERE "
                "s.sweep_id = ?1 GROUP BY j.status");
    q.bind(1, sweep_id);
    while (q.step()) {
      if (auto s = names::parse<JobStatus>(q.column_text(0))) out[*s] = q.column_int(1);
    }
    return out;
  });
}

Sweeps::Progress Sweeps::progress(std::int64_t sweep_id) {
  const std::string running = sql_status(JobStatus::kRunning);
  const std::string finished = sql_status(JobStatus::kDone) + "," +
                               sql_status(JobStatus::kFailed) + "," +
                               sql_status(JobStatus::kCancelled);
  const std::string sql =
      "SELECT COUNT(*), COALESCE(SUM(j.status IN (" + finished + ")), 0), "
      "  COALESCE(SUM(j.status = " + sql_status(JobStatus::kQueued) + "), 0), "
      "  COALESCE(SUM(j.status = " + running + "), 0), "
      "  COALESCE(SUM(CASE WHEN j.status = " + running + " THEN j.progress END), 0), "
      "  MAX(CASE WHEN j.status = " + running + " THEN j.eta_s END), "
      "  (SELECT AVG(r.wall_time_s) FROM results r JOIN sweep_jobs t ON t.job_id = r.job_id "
      "   WHERE t.sweep_id = ?1) "
      "FROM sweep_jobs s JOIN jobs j ON j.id = s.job_id WHERE s.sweep_id = ?1";
  return db_.read([&](Connection& db) {
    Progress p;
    Statement q(db.handle(), sql);
    q.bind(1, sweep_id);
    if (q.step()) {
      p.total = q.column_int(0);
      p.finished = q.column_int(1);
      p.queued = q.column_int(2);
      p.running = q.column_int(3);
      p.running_progress = q.column_double(4);
      p.running_max_eta_s = q.column_optional_double(5);
      p.mean_job_wall_s = q.column_optional_double(6);
    }
    return p;
  });
}

}  // namespace repose::storage
