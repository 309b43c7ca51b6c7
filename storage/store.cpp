#include "storage/store.hpp"

#include <sstream>

#include "storage/schema.hpp"

namespace repose::storage {
namespace {

constexpr const char* kNow = "strftime('%Y-%m-%dT%H:%M:%fZ','now')";

std::string sql_now(std::string text) {
  std::string out;
  const std::string key = "$NOW";
  std::size_t pos = 0;
  while (true) {
    const std::size_t at = text.find(key, pos);
    if (at == std::string::npos) break;
    out += text.substr(pos, at - pos);
    out += kNow;
    pos = at + key.size();
  }
  out += text.substr(pos);
  return out;
}

constexpr const char* kJobColumns =
    "id, request_json, spec_json, spec_hash, preset, status, progress, eta_s, phase, "
    "current_aor_deg, steady, "
    "attempts, error, cancel_requested, created_at, started_at, finished_at, updated_at";

JobRecord read_job(const Statement& q) {
  JobRecord j;
  j.id = q.column_int(0);
  j.request_json = q.column_text(1);
  j.spec_json = q.column_text(2);
  j.spec_hash = q.column_text(3);
  j.preset = q.column_text(4);
  j.status = parse_job_status(q.column_text(5)).value_or(JobStatus::kFailed);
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
  return j;
}

constexpr const char* kResultColumns =
    "id, job_id, source, preset, mu_s, mu_r, rpm, drum_diameter_m, aor_mean_deg, aor_std_deg, "
    "steady_from_s, steady_to_s, steady, n_particles, wall_time_s, particle_steps_per_s, "
    "engine_version, contact_law, spec_json, created_at";

ResultRecord read_result(const Statement& q) {
  ResultRecord r;
  r.id = q.column_int(0);
  r.job_id = q.column_optional_int(1);
  r.source = q.column_text(2);
  r.preset = q.column_text(3);
  r.mu_s = q.column_double(4);
  r.mu_r = q.column_double(5);
  r.rpm = q.column_double(6);
  r.drum_diameter_m = q.column_double(7);
  r.aor_mean_deg = q.column_double(8);
  r.aor_std_deg = q.column_double(9);
  r.steady_from_s = q.column_optional_double(10);
  r.steady_to_s = q.column_optional_double(11);
  r.steady = q.column_int(12) != 0;
  r.n_particles = q.column_optional_int(13);
  r.wall_time_s = q.column_optional_double(14);
  r.particle_steps_per_s = q.column_optional_double(15);
  r.engine_version = q.column_text(16);
  r.contact_law = q.column_text(17);
  r.spec_json = q.column_text(18);
  r.created_at = q.column_text(19);
  return r;
}

std::string ids_to_json(const std::vector<std::int64_t>& ids) {
  std::ostringstream out;
  out << '[';
  for (std::size_t i = 0; i < ids.size(); ++i) out << (i ? "," : "") << ids[i];
  out << ']';
  return out.str();
}

std::vector<std::int64_t> ids_from_json(const std::string& text) {
  std::vector<std::int64_t> ids;
  std::string number;
  for (char c : text) {
    if ((c >= '0' && c <= '9') || c == '-') {
      number += c;
    } else if (!number.empty()) {
      ids.push_back(std::stoll(number));
      number.clear();
    }
  }
  if (!number.empty()) ids.push_back(std::stoll(number));
  return ids;
}

constexpr const char* kModelColumns =
    "id, preset, form, coefficients_json, covariance_json, stderr_json, chi2_dof, n, domain_json, "
    "result_ids_json, model_json, fitted_at";

ModelVersionRecord read_model(const Statement& q) {
  ModelVersionRecord m;
  m.id = q.column_int(0);
  m.preset = q.column_text(1);
  m.form = q.column_text(2);
  m.coefficients_json = q.column_text(3);
  m.covariance_json = q.column_text(4);
  m.stderr_json = q.column_text(5);
  m.chi2_dof = q.column_double(6);
  m.n = q.column_int(7);
  m.domain_json = q.column_text(8);
  m.result_ids = ids_from_json(q.column_text(9));
  m.model_json = q.column_text(10);
  m.fitted_at = q.column_text(11);
  return m;
}

}  // namespace

Store::Store(const std::string& path) : path_(path), db_(std::make_unique<Connection>(path)) {
  db_->exec("PRAGMA journal_mode=WAL");
  db_->exec("PRAGMA synchronous=FULL");
  db_->exec("PRAGMA foreign_keys=ON");
  schema_version_ = migrate(*db_);
}

void Store::set_size_limit(std::int64_t bytes) {
  std::lock_guard lock(mutex_);
  std::int64_t page_size = 4096;
  {
    Statement q(db_->handle(), "PRAGMA page_size");
    if (q.step()) page_size = q.column_int(0);
  }
  // SQLite's default (and largest) cap stands for "no limit".
  const std::int64_t pages = bytes > 0 ? std::max<std::int64_t>(1, bytes / page_size) : 4294967294;
  db_->exec("PRAGMA max_page_count=" + std::to_string(pages));
}

// --- jobs ---------------------------------------------------------------------------------------

Store::Inserted Store::insert_job_locked(const NewJob& job, bool force) {
  if (!force) {
    Statement q(db_->handle(),
                std::string("SELECT ") + kJobColumns +
                    " FROM jobs WHERE spec_hash = ?1 AND status NOT IN ('failed','cancelled') "
                    "ORDER BY id LIMIT 1");
    q.bind(1, job.spec_hash);
    if (q.step()) return {read_job(q), false};
  }
  Statement ins(db_->handle(),
                sql_now("INSERT INTO jobs (request_json, spec_json, spec_hash, preset, status, "
                        "created_at, updated_at) VALUES (?1, ?2, ?3, ?4, 'queued', $NOW, $NOW)"));
  ins.bind(1, job.request_json).bind(2, job.spec_json).bind(3, job.spec_hash).bind(4, job.preset);
  ins.run();
  return {*get_job_locked(db_->last_insert_rowid()), true};
}

Store::Inserted Store::insert_job(const NewJob& job, bool force) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  Inserted out = insert_job_locked(job, force);
  tx.commit();
  return out;
}

std::optional<JobRecord> Store::get_job_locked(std::int64_t id) {
  Statement q(db_->handle(), std::string("SELECT ") + kJobColumns + " FROM jobs WHERE id = ?1");
  q.bind(1, id);
  if (!q.step()) return std::nullopt;
  return read_job(q);
}

std::optional<JobRecord> Store::get_job(std::int64_t id) {
  std::lock_guard lock(mutex_);
  return get_job_locked(id);
}

std::vector<JobRecord> Store::list_jobs(std::optional<JobStatus> status, std::int64_t limit,
                                        std::int64_t offset) {
  std::lock_guard lock(mutex_);
  std::string sql = std::string("SELECT ") + kJobColumns + " FROM jobs";
  if (status) sql += " WHERE status = ?3";
  sql += " ORDER BY id DESC LIMIT ?1 OFFSET ?2";
  Statement q(db_->handle(), sql);
  q.bind(1, limit).bind(2, offset);
  if (status) q.bind(3, to_string(*status));
  std::vector<JobRecord> out;
  while (q.step()) out.push_back(read_job(q));
  return out;
}

std::map<JobStatus, std::int64_t> Store::count_jobs_by_status() {
  std::lock_guard lock(mutex_);
  std::map<JobStatus, std::int64_t> out;
  for (JobStatus s : all_job_statuses()) out[s] = 0;
  Statement q(db_->handle(), "SELECT status, COUNT(*) FROM jobs GROUP BY status");
  while (q.step()) {
    if (auto s = parse_job_status(q.column_text(0))) out[*s] = q.column_int(1);
  }
  return out;
}

std::optional<JobRecord> Store::claim_next_job() {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  std::optional<std::int64_t> id;
  {
    Statement q(db_->handle(), "SELECT id FROM jobs WHERE status = 'queued' ORDER BY id LIMIT 1");
    if (q.step()) id = q.column_int(0);
  }
  if (!id) return std::nullopt;
  Statement up(db_->handle(),
               sql_now("UPDATE jobs SET status = 'running', progress = 0, eta_s = NULL, "
                       "phase = 'fill', started_at = $NOW, updated_at = $NOW WHERE id = ?1"));
  up.bind(1, *id);
  up.run();
  auto job = get_job_locked(*id);
  tx.commit();
  return job;
}

void Store::update_progress(std::int64_t id, const JobProgress& p) {
  std::lock_guard lock(mutex_);
  Statement q(db_->handle(),
              sql_now("UPDATE jobs SET progress = ?2, eta_s = ?3, phase = ?4, current_aor_deg = "
                      "?5, steady = ?6, updated_at = $NOW WHERE id = ?1 AND status = 'running'"));
  q.bind(1, id).bind(2, p.fraction).bind(3, p.eta_s).bind(4, p.phase);
  q.bind(5, p.current_aor_deg).bind(6, p.steady ? 1 : 0);
  q.run();
}

bool Store::cancel_requested(std::int64_t id) {
  std::lock_guard lock(mutex_);
  Statement q(db_->handle(), "SELECT cancel_requested FROM jobs WHERE id = ?1");
  q.bind(1, id);
  return q.step() && q.column_int(0) != 0;
}

void Store::write_series_locked(std::int64_t job_id, const Series& series) {
  Statement del(db_->handle(), "DELETE FROM series WHERE job_id = ?1");
  del.bind(1, job_id);
  del.run();
  Statement ins(db_->handle(),
                "INSERT INTO series (job_id, idx, t_s, aor_deg) VALUES (?1,?2,?3,?4)");
  const std::size_t n = std::min(series.t_s.size(), series.aor_deg.size());
  for (std::size_t i = 0; i < n; ++i) {
    ins.reset();
    ins.bind(1, job_id).bind(2, static_cast<std::int64_t>(i));
    ins.bind(3, series.t_s[i]).bind(4, series.aor_deg[i]);
    ins.run();
  }
}

std::int64_t Store::insert_result_locked(const ResultRecord& r) {
  Statement q(db_->handle(),
              sql_now("INSERT INTO results (job_id, source, preset, mu_s, mu_r, rpm, "
                      "drum_diameter_m, aor_mean_deg, aor_std_deg, steady_from_s, steady_to_s, "
                      "steady, n_particles, wall_time_s, particle_steps_per_s, engine_version, "
                      "contact_law, spec_json, created_at) VALUES (?1,?2,?3,?4,?5,?6,?7,?8,?9,"
                      "?10,?11,?12,?13,?14,?15,?16,?17,?18,$NOW)"));
  q.bind(1, r.job_id).bind(2, r.source).bind(3, r.preset).bind(4, r.mu_s).bind(5, r.mu_r);
  q.bind(6, r.rpm).bind(7, r.drum_diameter_m).bind(8, r.aor_mean_deg).bind(9, r.aor_std_deg);
  q.bind(10, r.steady_from_s).bind(11, r.steady_to_s).bind(12, r.steady ? 1 : 0);
  q.bind(13, r.n_particles).bind(14, r.wall_time_s).bind(15, r.particle_steps_per_s);
  q.bind(16, r.engine_version).bind(17, r.contact_law).bind(18, r.spec_json);
  q.run();
  return db_->last_insert_rowid();
}

std::int64_t Store::complete_job(std::int64_t id, ResultRecord result, const Series& series) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  result.job_id = id;
  write_series_locked(id, series);
  const std::int64_t result_id = insert_result_locked(result);
  Statement q(db_->handle(),
              sql_now("UPDATE jobs SET status = 'done', progress = 1, eta_s = 0, phase = NULL, "
                      "finished_at = $NOW, updated_at = $NOW WHERE id = ?1"));
  q.bind(1, id);
  q.run();
  tx.commit();
  return result_id;
}

void Store::fail_job(std::int64_t id, const std::string& reason, const Series& series) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  write_series_locked(id, series);
  Statement q(db_->handle(),
              sql_now("UPDATE jobs SET status = 'failed', error = ?2, eta_s = NULL, phase = NULL, "
                      "finished_at = $NOW, updated_at = $NOW WHERE id = ?1"));
  q.bind(1, id).bind(2, reason);
  q.run();
  tx.commit();
}

void Store::mark_cancelled(std::int64_t id, const Series& series) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  write_series_locked(id, series);
  Statement q(db_->handle(),
              sql_now("UPDATE jobs SET status = 'cancelled', eta_s = NULL, phase = NULL, "
                      "finished_at = $NOW, updated_at = $NOW WHERE id = ?1"));
  q.bind(1, id);
  q.run();
  tx.commit();
}

void Store::requeue_job(std::int64_t id) {
  std::lock_guard lock(mutex_);
  Statement q(db_->handle(),
              sql_now("UPDATE jobs SET status = 'queued', progress = 0, eta_s = NULL, phase = "
                      "NULL, current_aor_deg = NULL, steady = 0, started_at = NULL, updated_at = "
                      "$NOW WHERE id = ?1 AND status = 'running'"));
  q.bind(1, id);
  q.run();
}

Store::CancelOutcome Store::request_cancel(std::int64_t id) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  auto job = get_job_locked(id);
  if (!job) return CancelOutcome::kNotFound;
  CancelOutcome outcome = CancelOutcome::kAlreadyFinished;
  if (job->status == JobStatus::kQueued) {
    Statement q(db_->handle(),
                sql_now("UPDATE jobs SET status = 'cancelled', cancel_requested = 1, finished_at "
                        "= $NOW, updated_at = $NOW WHERE id = ?1"));
    q.bind(1, id);
    q.run();
    outcome = CancelOutcome::kCancelled;
  } else if (job->status == JobStatus::kRunning) {
    Statement q(db_->handle(),
                sql_now("UPDATE jobs SET cancel_requested = 1, updated_at = $NOW WHERE id = ?1"));
    q.bind(1, id);
    q.run();
    outcome = CancelOutcome::kRequested;
  }
  tx.commit();
  return outcome;
}

Store::Recovery Store::recover_interrupted(int max_attempts) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  Recovery out;
  // A cancel requested before the crash is honoured.
  Statement cancel(db_->handle(),
                   sql_now("UPDATE jobs SET status = 'cancelled', finished_at = $NOW, updated_at "
                           "= $NOW WHERE status = 'running' AND cancel_requested = 1"));
  cancel.run();
  Statement fail(db_->handle(),
                 sql_now("UPDATE jobs SET status = 'failed', attempts = attempts + 1, error = "
                         "'interrupted by a server exit ' || (attempts + 1) || ' times', "
                         "finished_at = $NOW, updated_at = $NOW WHERE status = 'running' AND "
                         "attempts + 1 >= ?1"));
  fail.bind(1, max_attempts);
  fail.run();
  out.failed = db_->changes();
  Statement requeue(db_->handle(),
                    sql_now("UPDATE jobs SET status = 'queued', attempts = attempts + 1, "
                            "progress = 0, eta_s = NULL, phase = NULL, current_aor_deg = NULL, "
                            "steady = 0, started_at = NULL, updated_at = $NOW WHERE status = "
                            "'running'"));
  requeue.run();
  out.requeued = db_->changes();
  tx.commit();
  return out;
}

Series Store::get_series(std::int64_t job_id) {
  std::lock_guard lock(mutex_);
  Statement q(db_->handle(), "SELECT t_s, aor_deg FROM series WHERE job_id = ?1 ORDER BY idx");
  q.bind(1, job_id);
  Series s;
  while (q.step()) {
    s.t_s.push_back(q.column_double(0));
    s.aor_deg.push_back(q.column_double(1));
  }
  return s;
}

// --- results ------------------------------------------------------------------------------------

std::int64_t Store::insert_result(ResultRecord result) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  const std::int64_t id = insert_result_locked(result);
  tx.commit();
  return id;
}

std::vector<std::int64_t> Store::insert_results(const std::vector<ResultRecord>& results) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  std::vector<std::int64_t> ids;
  for (const auto& r : results) ids.push_back(insert_result_locked(r));
  tx.commit();
  return ids;
}

std::optional<ResultRecord> Store::result_for_job(std::int64_t job_id) {
  std::lock_guard lock(mutex_);
  Statement q(db_->handle(),
              std::string("SELECT ") + kResultColumns + " FROM results WHERE job_id = ?1");
  q.bind(1, job_id);
  if (!q.step()) return std::nullopt;
  return read_result(q);
}

std::vector<ResultRecord> Store::list_results(const std::string& preset, std::int64_t limit,
                                              std::int64_t offset) {
  std::lock_guard lock(mutex_);
  std::string sql = std::string("SELECT ") + kResultColumns + " FROM results";
  if (!preset.empty()) sql += " WHERE preset = ?3";
  sql += " ORDER BY id LIMIT ?1 OFFSET ?2";
  Statement q(db_->handle(), sql);
  q.bind(1, limit).bind(2, offset);
  if (!preset.empty()) q.bind(3, preset);
  std::vector<ResultRecord> out;
  while (q.step()) out.push_back(read_result(q));
  return out;
}

std::int64_t Store::count_results(const std::string& preset) {
  std::lock_guard lock(mutex_);
  Statement q(db_->handle(), preset.empty() ? "SELECT COUNT(*) FROM results"
                                            : "SELECT COUNT(*) FROM results WHERE preset = ?1");
  if (!preset.empty()) q.bind(1, preset);
  q.step();
  return q.column_int(0);
}

// --- model versions -----------------------------------------------------------------------------

std::int64_t Store::insert_model_version(ModelVersionRecord m) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  Statement q(db_->handle(),
              sql_now("INSERT INTO model_versions (preset, form, coefficients_json, "
                      "covariance_json, stderr_json, chi2_dof, n, domain_json, result_ids_json, "
                      "model_json, fitted_at) VALUES (?1,?2,?3,?4,?5,?6,?7,?8,?9,?10,$NOW)"));
  q.bind(1, m.preset).bind(2, m.form).bind(3, m.coefficients_json).bind(4, m.covariance_json);
  q.bind(5, m.stderr_json).bind(6, m.chi2_dof).bind(7, m.n).bind(8, m.domain_json);
  q.bind(9, ids_to_json(m.result_ids)).bind(10, m.model_json);
  q.run();
  const std::int64_t id = db_->last_insert_rowid();
  tx.commit();
  return id;
}

std::vector<ModelVersionRecord> Store::list_model_versions(const std::string& preset) {
  std::lock_guard lock(mutex_);
  std::string sql = std::string("SELECT ") + kModelColumns + " FROM model_versions";
  if (!preset.empty()) sql += " WHERE preset = ?1";
  sql += " ORDER BY id";
  Statement q(db_->handle(), sql);
  if (!preset.empty()) q.bind(1, preset);
  std::vector<ModelVersionRecord> out;
  while (q.step()) out.push_back(read_model(q));
  return out;
}

std::optional<ModelVersionRecord> Store::latest_model_version(const std::string& preset) {
  std::lock_guard lock(mutex_);
  Statement q(db_->handle(), std::string("SELECT ") + kModelColumns +
                                 " FROM model_versions WHERE preset = ?1 ORDER BY id DESC LIMIT 1");
  q.bind(1, preset);
  if (!q.step()) return std::nullopt;
  return read_model(q);
}

std::optional<ModelVersionRecord> Store::get_model_version(std::int64_t id) {
  std::lock_guard lock(mutex_);
  Statement q(db_->handle(),
              std::string("SELECT ") + kModelColumns + " FROM model_versions WHERE id = ?1");
  q.bind(1, id);
  if (!q.step()) return std::nullopt;
  return read_model(q);
}

// --- sweeps -------------------------------------------------------------------------------------

SweepRecord Store::create_sweep(const std::string& kind, const std::string& request_json,
                                const std::vector<NewJob>& jobs, bool force) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  Statement q(db_->handle(), sql_now("INSERT INTO sweeps (kind, request_json, created_at) VALUES "
                                     "(?1, ?2, $NOW)"));
  q.bind(1, kind).bind(2, request_json);
  q.run();
  SweepRecord sweep;
  sweep.id = db_->last_insert_rowid();
  sweep.kind = kind;
  sweep.request_json = request_json;
  Statement link(db_->handle(),
                 "INSERT OR IGNORE INTO sweep_jobs (sweep_id, job_id) VALUES (?1, ?2)");
  for (const NewJob& job : jobs) {
    const Inserted ins = insert_job_locked(job, force);
    link.reset();
    link.bind(1, sweep.id).bind(2, ins.job.id);
    link.run();
    sweep.job_ids.push_back(ins.job.id);
  }
  {
    Statement t(db_->handle(), "SELECT created_at FROM sweeps WHERE id = ?1");
    t.bind(1, sweep.id);
    if (t.step()) sweep.created_at = t.column_text(0);
  }
  tx.commit();
  return sweep;
}

std::optional<SweepRecord> Store::get_sweep(std::int64_t id) {
  std::lock_guard lock(mutex_);
  Statement q(db_->handle(), "SELECT id, kind, request_json, created_at FROM sweeps WHERE id = ?1");
  q.bind(1, id);
  if (!q.step()) return std::nullopt;
  SweepRecord s;
  s.id = q.column_int(0);
  s.kind = q.column_text(1);
  s.request_json = q.column_text(2);
  s.created_at = q.column_text(3);
  Statement j(db_->handle(), "SELECT job_id FROM sweep_jobs WHERE sweep_id = ?1 ORDER BY job_id");
  j.bind(1, id);
  while (j.step()) s.job_ids.push_back(j.column_int(0));
  return s;
}

std::map<JobStatus, std::int64_t> Store::count_sweep_jobs_by_status(std::int64_t sweep_id) {
  std::lock_guard lock(mutex_);
  std::map<JobStatus, std::int64_t> out;
  for (JobStatus s : all_job_statuses()) out[s] = 0;
  Statement q(db_->handle(),
              "SELECT j.status, COUNT(*) FROM sweep_jobs s JOIN jobs j ON j.id = s.job_id WHERE "
              "s.sweep_id = ?1 GROUP BY j.status");
  q.bind(1, sweep_id);
  while (q.step()) {
    if (auto s = parse_job_status(q.column_text(0))) out[*s] = q.column_int(1);
  }
  return out;
}

Store::SweepProgress Store::sweep_progress(std::int64_t sweep_id) {
  std::lock_guard lock(mutex_);
  SweepProgress p;
  Statement q(
      db_->handle(),
      "SELECT COUNT(*), "
      "  COALESCE(SUM(j.status IN ('done','failed','cancelled')), 0), "
      "  COALESCE(SUM(j.status = 'queued'), 0), COALESCE(SUM(j.status = 'running'), 0), "
      "  COALESCE(SUM(CASE WHEN j.status = 'running' THEN j.progress END), 0), "
      "  MAX(CASE WHEN j.status = 'running' THEN j.eta_s END), "
      "  (SELECT AVG(r.wall_time_s) FROM results r JOIN sweep_jobs t ON t.job_id = r.job_id "
      "   WHERE t.sweep_id = ?1) "
      "FROM sweep_jobs s JOIN jobs j ON j.id = s.job_id WHERE s.sweep_id = ?1");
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
}

// --- measurements -------------------------------------------------------------------------------

std::int64_t Store::insert_measurement(MeasurementRecord m) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  Statement q(db_->handle(),
              sql_now("INSERT INTO measurements (material, rpm, aor_deg, aor_std_deg, "
                      "drum_diameter_m, source, created_at) VALUES (?1,?2,?3,?4,?5,?6,$NOW)"));
  q.bind(1, m.material).bind(2, m.rpm).bind(3, m.aor_deg).bind(4, m.aor_std_deg);
  q.bind(5, m.drum_diameter_m).bind(6, m.source);
  q.run();
  const std::int64_t id = db_->last_insert_rowid();
  tx.commit();
  return id;
}

std::vector<MeasurementRecord> Store::list_measurements(const std::string& material) {
  std::lock_guard lock(mutex_);
  std::string sql =
      "SELECT id, material, rpm, aor_deg, aor_std_deg, drum_diameter_m, source, created_at FROM "
      "measurements";
  if (!material.empty()) sql += " WHERE material = ?1";
  sql += " ORDER BY id";
  Statement q(db_->handle(), sql);
  if (!material.empty()) q.bind(1, material);
  std::vector<MeasurementRecord> out;
  while (q.step()) {
    MeasurementRecord m;
    m.id = q.column_int(0);
    m.material = q.column_text(1);
    m.rpm = q.column_double(2);
    m.aor_deg = q.column_double(3);
    m.aor_std_deg = q.column_optional_double(4);
    m.drum_diameter_m = q.column_optional_double(5);
    m.source = q.column_text(6);
    m.created_at = q.column_text(7);
    out.push_back(m);
  }
  return out;
}

}  // namespace repose::storage
