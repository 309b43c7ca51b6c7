#include "storage/model_versions.hpp"

#include <functional>

namespace repose::storage {
namespace {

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

std::vector<ModelVersionRecord> select_models(Connection& db, const std::string& where,
                                              const std::function<void(Statement&)>& bind) {
  Statement q(db.handle(), std::string("SELECT ") + kModelColumns + " FROM model_versions " + where);
  bind(q);
  std::vector<ModelVersionRecord> out;
  while (q.step()) out.push_back(read_model(q));
  return out;
}

}  // namespace

void insert_model_version_row(Connection& db, ModelVersionRecord* m) {
  Statement q(db.handle(),
              sql_now("INSERT INTO model_versions (preset, form, coefficients_json, "
                      "covariance_json, stderr_json, chi2_dof, n, domain_json, result_ids_json, "
                      "model_json, fitted_at) VALUES (?1,?2,?3,?4,?5,?6,?7,?8,?9,?10,$NOW)"));
  q.bind(1, m->preset).bind(2, m->form).bind(3, m->coefficients_json).bind(4, m->covariance_json);
  q.bind(5, m->stderr_json).bind(6, m->chi2_dof).bind(7, m->n).bind(8, m->domain_json);
  q.bind(9, ids_to_json(m->result_ids)).bind(10, m->model_json);
  q.run();
  m->id = db.last_insert_rowid();
  Statement t(db.handle(), "SELECT fitted_at FROM model_versions WHERE id = ?1");
  t.bind(1, m->id);
  if (t.step()) m->fitted_at = t.column_text(0);
}

ModelVersionRecord ModelVersions::insert(ModelVersionRecord record) {
  return db_.with([&](Connection& db) {
    Transaction tx(db);
    insert_model_version_row(db, &record);
    tx.commit();
    return record;
  });
}

std::vector<ModelVersionRecord> ModelVersions::list(const std::string& preset) {
  return db_.read([&](Connection& db) {
    return select_models(db, preset.empty() ? "ORDER BY id" : "WHERE preset = ?1 ORDER BY id",
                         [&](Statement& q) {
                           if (!preset.empty()) q.bind(1, preset);
                         });
  });
}

std::optional<ModelVersionRecord> ModelVersions::latest(const std::string& preset) {
  auto rows = db_.read([&](Connection& db) {
    return select_models(db, "WHERE preset = ?1 ORDER BY id DESC LIMIT 1",
                         [&](Statement& q) { q.bind(1, preset); });
  });
  if (rows.empty()) return std::nullopt;
  return rows.front();
}

std::optional<ModelVersionRecord> ModelVersions::get(std::int64_t id) {
  auto rows = db_.read([&](Connection& db) {
    return select_models(db, "WHERE id = ?1", [&](Statement& q) { q.bind(1, id); });
  });
  if (rows.empty()) return std::nullopt;
  return rows.front();
}

}  // namespace repose::storage
