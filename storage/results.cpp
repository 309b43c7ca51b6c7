#include "storage/results.hpp"

namespace repose::storage {
namespace {

constexpr const char* kResultColumns =
    "id, job_id, source, preset, mu_s, mu_r, rpm, drum_diameter_m, aor_mean_deg, aor_std_deg, "
    "steady_from_s, steady_to_s, steady, n_particles, wall_time_s, particle_steps_per_s, "
    "engine_version, contact_law, spec_json, created_at, aor_sd_deg, warm_start_job_id, "
    "CASE WHEN json_valid(spec_json) THEN json_extract(spec_json, '$.seed') END, "
    "(SELECT warm_start FROM jobs WHERE jobs.id = results.job_id)";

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
  r.aor_sd_deg = q.column_optional_double(20);
  r.warm_start_job_id = q.column_optional_int(21);
  r.seed = q.column_optional_int(22);
  if (const auto warm = q.column_optional_int(23)) r.job_warm_start = *warm != 0;
  return r;
}

}  // namespace

ResultInserter::ResultInserter(Connection& db)
    : db_(db),
      q_(db.handle(),
         sql_now("INSERT INTO results (job_id, source, preset, mu_s, mu_r, rpm, drum_diameter_m, "
                 "aor_mean_deg, aor_std_deg, steady_from_s, steady_to_s, steady, n_particles, "
                 "wall_time_s, particle_steps_per_s, engine_version, contact_law, spec_json, "
                 "aor_sd_deg, warm_start_job_id, created_at) VALUES (?1,?2,?3,?4,?5,?6,?7,?8,?9,"
                 "?10,?11,?12,?13,?14,?15,?16,?17,?18,?19,?20,$NOW)")) {}

std::int64_t ResultInserter::insert(const ResultRecord& r) {
  q_.reset();
  q_.bind(1, r.job_id).bind(2, r.source).bind(3, r.preset).bind(4, r.mu_s).bind(5, r.mu_r);
  q_.bind(6, r.rpm).bind(7, r.drum_diameter_m).bind(8, r.aor_mean_deg).bind(9, r.aor_std_deg);
  q_.bind(10, r.steady_from_s).bind(11, r.steady_to_s).bind(12, r.steady ? 1 : 0);
  q_.bind(13, r.n_particles).bind(14, r.wall_time_s).bind(15, r.particle_steps_per_s);
  q_.bind(16, r.engine_version).bind(17, r.contact_law).bind(18, r.spec_json);
  q_.bind(19, r.aor_sd_deg).bind(20, r.warm_start_job_id);
  q_.run();
  return db_.last_insert_rowid();
}

std::int64_t insert_result_row(Connection& db, const ResultRecord& result) {
  return ResultInserter(db).insert(result);
}

std::int64_t Results::insert(const ResultRecord& result) {
  return insert_all({result}).front();
}

std::vector<std::int64_t> Results::insert_all(const std::vector<ResultRecord>& results) {
  return db_.with([&](Connection& db) {
    Transaction tx(db);
    ResultInserter inserter(db);
    std::vector<std::int64_t> ids;
    ids.reserve(results.size());
    for (const auto& r : results) ids.push_back(inserter.insert(r));
    tx.commit();
    return ids;
  });
}

std::optional<ResultRecord> Results::for_job(std::int64_t job_id) {
  return db_.read([&](Connection& db) -> std::optional<ResultRecord> {
    Statement q(db.handle(),
                std::string("SELECT ") + kResultColumns + " FROM results WHERE job_id = ?1");
    q.bind(1, job_id);
    if (!q.step()) return std::nullopt;
    return read_result(q);
  });
}

std::vector<ResultRecord> Results::list(const std::string& preset, std::int64_t limit,
                                        std::int64_t offset,
                                        std::optional<std::int64_t> after_id) {
  return db_.read([&](Connection& db) {
    std::string sql = std::string("SELECT ") + kResultColumns + " FROM results WHERE 1";
    if (!preset.empty()) sql += " AND preset = ?3";
    if (after_id) sql += " AND id > ?4";
    sql += " ORDER BY id LIMIT ?1 OFFSET ?2";
    Statement q(db.handle(), sql);
    q.bind(1, limit).bind(2, offset);
    if (!preset.empty()) q.bind(3, preset);
    if (after_id) q.bind(4, *after_id);
    std::vector<ResultRecord> out;
    while (q.step()) out.push_back(read_result(q));
    return out;
  });
}

std::int64_t Results::count(const std::string& preset) {
  return db_.read([&](Connection& db) {
    Statement q(db.handle(), preset.empty() ? "SELECT COUNT(*) FROM results"
                                            : "SELECT COUNT(*) FROM results WHERE preset = ?1");
    if (!preset.empty()) q.bind(1, preset);
    q.step();
    return q.column_int(0);
  });
}

std::vector<FitRow> Results::fit_rows(const std::string& preset) {
  return db_.read([&](Connection& db) {
    Statement q(db.handle(),
                "SELECT id, rpm, drum_diameter_m, mu_s, mu_r, aor_mean_deg, aor_sd_deg, "
                "aor_std_deg FROM results WHERE preset = ?1 ORDER BY id");
    q.bind(1, preset);
    std::vector<FitRow> out;
    while (q.step()) {
      out.push_back({q.column_int(0), q.column_double(1), q.column_double(2), q.column_double(3),
                     q.column_double(4), q.column_double(5), q.column_optional_double(6),
                     q.column_double(7)});
    }
    return out;
  });
}

}  // namespace repose::storage
