#include "storage/measurement_store.hpp"

#include <string_view>

namespace repose::storage {
namespace {

constexpr const char* kNow = "strftime('%Y-%m-%dT%H:%M:%fZ','now')";

std::string with_now(std::string_view sql) {
  constexpr std::string_view key = "$NOW";
  std::string out;
  for (auto at = sql.find(key); at != std::string_view::npos; at = sql.find(key)) {
    out.append(sql.substr(0, at)).append(kNow);
    sql.remove_prefix(at + key.size());
  }
  return out.append(sql);
}

std::string ids_json(const std::vector<std::int64_t>& ids) {
  std::string s = "[";
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (i) s += ',';
    s += std::to_string(ids[i]);
  }
  s += ']';
  return s;
}

DatasetRecord read_dataset(const Statement& q, bool with_body) {
  DatasetRecord d;
  d.id = q.column_int(0);
  d.name = q.column_text(1);
  d.format = q.column_text(2);
  if (with_body) d.body = q.column_text(3);
  d.n = q.column_int(4);
  d.columns_json = q.column_text(5);
  d.created_at = q.column_text(6);
  return d;
}

}  // namespace

MeasurementStore::MeasurementStore(const std::string& path)
    : db_(std::make_unique<Connection>(path)) {
  db_->exec("PRAGMA foreign_keys=ON");
}

std::optional<DatasetRecord> MeasurementStore::insert_dataset(DatasetRecord d) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  {
    Statement exists(db_->handle(), "SELECT 1 FROM measurement_datasets WHERE name = ?1");
    exists.bind(1, d.name);
    if (exists.step()) return std::nullopt;
  }
  Statement q(db_->handle(),
              with_now("INSERT INTO measurement_datasets (name, format, body, n, columns_json, "
                       "created_at) VALUES (?1, ?2, ?3, ?4, ?5, $NOW)"));
  q.bind(1, d.name).bind(2, d.format).bind(3, d.body).bind(4, d.n).bind(5, d.columns_json);
  q.run();
  d.id = db_->last_insert_rowid();
  tx.commit();
  Statement t(db_->handle(), "SELECT created_at FROM measurement_datasets WHERE id = ?1");
  t.bind(1, d.id);
  if (t.step()) d.created_at = t.column_text(0);
  return d;
}

std::optional<DatasetRecord> MeasurementStore::get_dataset(const std::string& name) {
  std::lock_guard lock(mutex_);
  Statement q(db_->handle(),
              "SELECT id, name, format, body, n, columns_json, created_at FROM "
              "measurement_datasets WHERE name = ?1");
  q.bind(1, name);
  if (!q.step()) return std::nullopt;
  return read_dataset(q, true);
}

std::vector<DatasetRecord> MeasurementStore::list_datasets() {
  std::lock_guard lock(mutex_);
  Statement q(db_->handle(),
              "SELECT id, name, format, '', n, columns_json, created_at FROM "
              "measurement_datasets ORDER BY id");
  std::vector<DatasetRecord> out;
  while (q.step()) out.push_back(read_dataset(q, false));
  return out;
}

ExtensionRecord MeasurementStore::insert_extension(ModelVersionRecord* m, ExtensionRecord e) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  {
    Statement q(db_->handle(),
                with_now("INSERT INTO model_versions (preset, form, coefficients_json, "
                         "covariance_json, stderr_json, chi2_dof, n, domain_json, "
                         "result_ids_json, model_json, fitted_at) VALUES "
                         "(?1,?2,?3,?4,?5,?6,?7,?8,?9,?10,$NOW)"));
    q.bind(1, m->preset).bind(2, m->form).bind(3, m->coefficients_json);
    q.bind(4, m->covariance_json).bind(5, m->stderr_json).bind(6, m->chi2_dof).bind(7, m->n);
    q.bind(8, m->domain_json).bind(9, ids_json(m->result_ids)).bind(10, m->model_json);
    q.run();
    m->id = db_->last_insert_rowid();
  }
  e.model_version_id = m->id;
  Statement q(db_->handle(),
              with_now("INSERT INTO model_extensions (dataset_id, baseline, term, "
                       "model_version_id, before_json, after_json, diagnosis_json, created_at) "
                       "VALUES (?1,?2,?3,?4,?5,?6,?7,$NOW)"));
  q.bind(1, e.dataset_id).bind(2, e.baseline).bind(3, e.term).bind(4, e.model_version_id);
  q.bind(5, e.before_json).bind(6, e.after_json).bind(7, e.diagnosis_json);
  q.run();
  e.id = db_->last_insert_rowid();
  tx.commit();
  Statement t(db_->handle(), "SELECT fitted_at FROM model_versions WHERE id = ?1");
  t.bind(1, m->id);
  if (t.step()) m->fitted_at = e.created_at = t.column_text(0);
  return e;
}

std::vector<ExtensionRecord> MeasurementStore::list_extensions(std::int64_t dataset_id) {
  std::lock_guard lock(mutex_);
  Statement q(db_->handle(),
              "SELECT id, dataset_id, baseline, term, model_version_id, before_json, after_json, "
              "diagnosis_json, created_at FROM model_extensions WHERE dataset_id = ?1 ORDER BY id");
  q.bind(1, dataset_id);
  std::vector<ExtensionRecord> out;
  while (q.step()) {
    ExtensionRecord e;
    e.id = q.column_int(0);
    e.dataset_id = q.column_int(1);
    e.baseline = q.column_text(2);
    e.term = q.column_text(3);
    e.model_version_id = q.column_optional_int(4);
    e.before_json = q.column_text(5);
    e.after_json = q.column_text(6);
    e.diagnosis_json = q.column_text(7);
    e.created_at = q.column_text(8);
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace repose::storage
