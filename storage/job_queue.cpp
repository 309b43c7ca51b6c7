#include "storage/job_queue.hpp"

#include "storage/job_table.hpp"
#include "storage/results.hpp"

namespace repose::storage {
namespace {

void write_series_rows(Connection& db, std::int64_t job_id, const Series& series) {
  Statement del(db.handle(), "DELETE FROM series WHERE job_id = ?1");
  del.bind(1, job_id);
  del.run();
  Statement ins(db.handle(), "INSERT INTO series (job_id, idx, t_s, aor_deg) VALUES (?1,?2,?3,?4)");
  const std::size_t n = std::min(series.t_s.size(), series.aor_deg.size());
  for (std::size_t i = 0; i < n; ++i) {
    ins.reset();
    ins.bind(1, job_id).bind(2, static_cast<std::int64_t>(i));
    ins.bind(3, series.t_s[i]).bind(4, series.aor_deg[i]);
    ins.run();
  }
}

// Ends a running job with its series in one transaction.
void finish_with_series(Database& database, std::int64_t id, JobStatus to, const Series& series,
                        std::string_view extra = {}, const std::string* text = nullptr) {
  database.with([&](Connection& db) {
    Transaction tx(db);
    write_series_rows(db, id, series);
    move_job(db, id, to, extra, text);
    tx.commit();
  });
}

}  // namespace

JobQueue::Inserted insert_job_row(Connection& db, const NewJob& job, bool force) {
  if (!force) {
    Statement q(db.handle(), std::string("SELECT ") + kJobColumns +
                                 " FROM jobs WHERE spec_hash = ?1 AND warm_start = ?2"
                                 " AND cancel_requested = 0 AND status NOT IN (" +
                                 sql_status(JobStatus::kFailed) + "," +
                                 sql_status(JobStatus::kCancelled) + ") ORDER BY id LIMIT 1");
    q.bind(1, job.spec_hash).bind(2, job.warm_start ? 1 : 0);
    if (q.step()) return {read_job(q), false};
  }
  Statement ins(db.handle(),
                sql_now("INSERT INTO jobs (request_json, spec_json, spec_hash, preset, warm_start, "
                        "label, status, created_at, updated_at) VALUES (?1, ?2, ?3, ?4, ?5, ?6, " +
                        sql_status(JobStatus::kQueued) + ", $NOW, $NOW)"));
  ins.bind(1, job.request_json).bind(2, job.spec_json).bind(3, job.spec_hash).bind(4, job.preset);
  ins.bind(5, job.warm_start ? 1 : 0);
  if (job.label.empty()) {
    ins.bind_null(6);
  } else {
    ins.bind(6, job.label);
  }
  ins.run();
  return {*get_job_row(db, db.last_insert_rowid()), true};
}

JobQueue::Inserted JobQueue::insert(const NewJob& job, bool force, const IdempotencyKey* key) {
  return db_.with([&](Connection& db) {
    Transaction tx(db);
    if (key) {
      const KeyFound found = find_key(db, *key);
      if (found.match == KeyMatch::kSame) {
        Inserted again{get_job_row(db, found.target_id).value_or(JobRecord{}), false,
                       KeyMatch::kSame};
        tx.commit();  // the keys forgotten
        return again;
      }
      if (found.match == KeyMatch::kOther) return Inserted{JobRecord{}, false, KeyMatch::kOther};
    }
    Inserted out = insert_job_row(db, job, force);
    if (key) remember_key(db, *key, out.job.id);
    tx.commit();
    return out;
  });
}

std::optional<JobRecord> JobQueue::get(std::int64_t id) {
  return db_.read([&](Connection& db) { return get_job_row(db, id); });
}

std::optional<JobRecord> JobQueue::claim_next() {
  return db_.with([&](Connection& db) -> std::optional<JobRecord> {
    Transaction tx(db);
    std::optional<std::int64_t> id;
    {
      Statement q(db.handle(), "SELECT id FROM jobs WHERE status = " +
                                   sql_status(JobStatus::kQueued) + " ORDER BY id LIMIT 1");
      if (q.step()) id = q.column_int(0);
    }
    if (!id) return std::nullopt;
    move_job(db, *id, JobStatus::kRunning);
    auto job = get_job_row(db, *id);
    tx.commit();
    return job;
  });
}

void JobQueue::update_progress(std::int64_t id, const JobProgress& p, const Series* so_far) {
  db_.with([&](Connection& db) {
    Transaction tx(db);
    if (so_far && get_job_row(db, id).value_or(JobRecord{}).status == JobStatus::kRunning) {
      write_series_rows(db, id, *so_far);
    }
    Statement q(db.handle(),
                sql_now("UPDATE jobs SET progress = ?2, eta_s = ?3, phase = ?4, current_aor_deg = "
                        "?5, steady = ?6, updated_at = $NOW WHERE id = ?1 AND status = " +
                        sql_status(JobStatus::kRunning)));
    q.bind(1, id).bind(2, p.fraction).bind(3, p.eta_s).bind(4, p.phase);
    q.bind(5, p.current_aor_deg).bind(6, p.steady ? 1 : 0);
    q.run();
    tx.commit();
  });
}

void JobQueue::set_executor_ref(std::int64_t id, const std::string& ref) {
  db_.with([&](Connection& db) {
    Statement q(db.handle(), sql_now("UPDATE jobs SET executor_ref = ?2, updated_at = $NOW WHERE "
                                     "id = ?1 AND status = " +
                                     sql_status(JobStatus::kRunning)));
    q.bind(1, id).bind(2, ref);
    q.run();
  });
}

void JobQueue::set_phase(std::int64_t id, const std::string& phase) {
  db_.with([&](Connection& db) {
    Statement q(db.handle(), sql_now("UPDATE jobs SET phase = ?2, updated_at = $NOW WHERE id = ?1 "
                                     "AND status = " +
                                     sql_status(JobStatus::kRunning)));
    q.bind(1, id).bind(2, phase);
    q.run();
  });
}

bool JobQueue::retry_or_fail(std::int64_t id, const std::string& reason, int max_attempts,
                             const Series& series) {
  const bool retried = db_.with([&](Connection& db) {
    Transaction tx(db);
    auto job = get_job_row(db, id);
    if (!job || job->status != JobStatus::kRunning) return false;
    const int attempts = job->attempts + 1;
    const bool retry = attempts < max_attempts;
    if (retry) {
      move_job(db, id, JobStatus::kQueued, ", attempts = attempts + 1, error = ?2", &reason);
    } else {
      const std::string error = reason + " (" + std::to_string(attempts) + " attempts)";
      write_series_rows(db, id, series);
      move_job(db, id, JobStatus::kFailed, ", attempts = attempts + 1, error = ?2", &error);
    }
    tx.commit();
    return retry;
  });
  if (!retried) finished(id);
  return retried;
}

bool JobQueue::cancel_requested(std::int64_t id) {
  return db_.read([&](Connection& db) {
    Statement q(db.handle(), "SELECT cancel_requested FROM jobs WHERE id = ?1");
    q.bind(1, id);
    return q.step() && q.column_int(0) != 0;
  });
}

std::int64_t JobQueue::complete(std::int64_t id, ResultRecord result, const Series& series) {
  const std::int64_t out = db_.with([&](Connection& db) {
    Transaction tx(db);
    result.job_id = id;
    write_series_rows(db, id, series);
    const std::int64_t result_id = insert_result_row(db, result);
    move_job(db, id, JobStatus::kDone);
    tx.commit();
    return result_id;
  });
  finished(id);
  return out;
}

void JobQueue::fail(std::int64_t id, const std::string& reason, const Series& series) {
  finish_with_series(db_, id, JobStatus::kFailed, series, ", error = ?2", &reason);
  finished(id);
}

void JobQueue::mark_cancelled(std::int64_t id, const Series& series) {
  finish_with_series(db_, id, JobStatus::kCancelled, series);
  finished(id);
}

void JobQueue::finished(std::int64_t id) const {
  if (on_finished_) on_finished_(id);
}

void JobQueue::requeue(std::int64_t id) {
  db_.with([&](Connection& db) { move_job(db, id, JobStatus::kQueued); });
}

JobQueue::CancelOutcome JobQueue::request_cancel(std::int64_t id) {
  const CancelOutcome outcome = db_.with([&](Connection& db) {
    Transaction tx(db);
    auto job = get_job_row(db, id);
    if (!job) return CancelOutcome::kNotFound;
    CancelOutcome outcome = CancelOutcome::kAlreadyFinished;
    if (job->status == JobStatus::kQueued) {
      move_job(db, id, JobStatus::kCancelled, ", cancel_requested = 1");
      outcome = CancelOutcome::kCancelled;
    } else if (job->status == JobStatus::kRunning) {
      Statement q(db.handle(),
                  sql_now("UPDATE jobs SET cancel_requested = 1, updated_at = $NOW WHERE id = ?1"));
      q.bind(1, id);
      q.run();
      outcome = CancelOutcome::kRequested;
    }
    tx.commit();
    return outcome;
  });
  if (outcome == CancelOutcome::kCancelled) finished(id);
  return outcome;
}

JobQueue::Recovery JobQueue::recover_interrupted(int max_attempts, bool keep_placed) {
  return db_.with([&](Connection& db) {
    Transaction tx(db);
    Recovery out;
    // Placed jobs still run elsewhere; the executor re-attaches to them (see running_placed()).
    const std::string which = keep_placed ? "executor_ref IS NULL" : "1";
    // A cancel requested before the crash is honoured.
    Statement cancel(db.handle(), move_sql(JobStatus::kCancelled, "",
                                           "status = " + sql_status(JobStatus::kRunning) +
                                               " AND cancel_requested = 1 AND " + which));
    cancel.run();
    Statement fail(db.handle(),
                   move_sql(JobStatus::kFailed,
                            ", attempts = attempts + 1, error = 'interrupted by a server exit ' "
                            "|| (attempts + 1) || ' times'",
                            "attempts + 1 >= ?1 AND " + which));
    fail.bind(1, max_attempts);
    fail.run();
    out.failed = db.changes();
    Statement requeue(db.handle(),
                      move_sql(JobStatus::kQueued, ", attempts = attempts + 1", which));
    requeue.run();
    out.requeued = db.changes();
    Statement kept(db.handle(),
                   "SELECT COUNT(*) FROM jobs WHERE status = " + sql_status(JobStatus::kRunning));
    if (kept.step()) out.kept = kept.column_int(0);
    tx.commit();
    return out;
  });
}

std::vector<JobRecord> JobQueue::running_placed() {
  return db_.with([&](Connection& db) {
    Statement q(db.handle(), std::string("SELECT ") + kJobColumns +
                                 " FROM jobs WHERE status = " + sql_status(JobStatus::kRunning) +
                                 " AND executor_ref IS NOT NULL ORDER BY id");
    std::vector<JobRecord> out;
    while (q.step()) out.push_back(read_job(q));
    return out;
  });
}

Series JobQueue::series(std::int64_t job_id) {
  return db_.read([&](Connection& db) {
    Statement q(db.handle(), "SELECT t_s, aor_deg FROM series WHERE job_id = ?1 ORDER BY idx");
    q.bind(1, job_id);
    Series s;
    while (q.step()) {
      s.t_s.push_back(q.column_double(0));
      s.aor_deg.push_back(q.column_double(1));
    }
    return s;
  });
}

}  // namespace repose::storage
