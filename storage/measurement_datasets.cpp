#include "storage/measurement_datasets.hpp"

#include "storage/model_versions.hpp"

namespace repose::storage {
namespace {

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

std::optional<std::int64_t> dataset_id(Connection& db, const std::string& name) {
  Statement q(db.handle(), "SELECT id FROM measurement_datasets WHERE name = ?1");
  q.bind(1, name);
  if (!q.step()) return std::nullopt;
  return q.column_int(0);
}

bool has_extensions(Connection& db, std::int64_t id) {
  Statement q(db.handle(), "SELECT 1 FROM model_extensions WHERE dataset_id = ?1 LIMIT 1");
  q.bind(1, id);
  return q.step();
}

void read_created_at(Connection& db, DatasetRecord* d) {
  Statement t(db.handle(), "SELECT created_at FROM measurement_datasets WHERE id = ?1");
  t.bind(1, d->id);
  if (t.step()) d->created_at = t.column_text(0);
}

}  // namespace

DatasetChange MeasurementDatasets::replace(DatasetRecord* d) {
  return db_.with([&](Connection& db) {
    Transaction tx(db);
    const std::optional<std::int64_t> id = dataset_id(db, d->name);
    if (!id) {
      Statement q(db.handle(),
                  sql_now("INSERT INTO measurement_datasets (name, format, body, n, columns_json, "
                          "created_at) VALUES (?1, ?2, ?3, ?4, ?5, $NOW)"));
      q.bind(1, d->name).bind(2, d->format).bind(3, d->body).bind(4, d->n);
      q.bind(5, d->columns_json);
      q.run();
      d->id = db.last_insert_rowid();
    } else {
      if (has_extensions(db, *id)) return DatasetChange::kReferenced;
      Statement q(db.handle(),
                  sql_now("UPDATE measurement_datasets SET format = ?2, body = ?3, n = ?4, "
                          "columns_json = ?5, created_at = $NOW WHERE id = ?1"));
      q.bind(1, *id).bind(2, d->format).bind(3, d->body).bind(4, d->n).bind(5, d->columns_json);
      q.run();
      d->id = *id;
    }
    tx.commit();
    read_created_at(db, d);
    return id ? DatasetChange::kReplaced : DatasetChange::kCreated;
  });
}

DatasetChange MeasurementDatasets::remove(const std::string& name) {
  return db_.with([&](Connection& db) {
    Transaction tx(db);
    const std::optional<std::int64_t> id = dataset_id(db, name);
    if (!id) return DatasetChange::kNotFound;
    if (has_extensions(db, *id)) return DatasetChange::kReferenced;
    Statement q(db.handle(), "DELETE FROM measurement_datasets WHERE id = ?1");
    q.bind(1, *id);
    q.run();
    tx.commit();
    return DatasetChange::kRemoved;
  });
}

std::optional<DatasetRecord> MeasurementDatasets::insert(DatasetRecord d) {
  return db_.with([&](Connection& db) -> std::optional<DatasetRecord> {
    Transaction tx(db);
    {
      Statement exists(db.handle(), "SELECT 1 FROM measurement_datasets WHERE name = ?1");
      exists.bind(1, d.name);
      if (exists.step()) return std::nullopt;
    }
    Statement q(db.handle(),
                sql_now("INSERT INTO measurement_datasets (name, format, body, n, columns_json, "
                        "created_at) VALUES (?1, ?2, ?3, ?4, ?5, $NOW)"));
    q.bind(1, d.name).bind(2, d.format).bind(3, d.body).bind(4, d.n).bind(5, d.columns_json);
    q.run();
    d.id = db.last_insert_rowid();
    tx.commit();
    Statement t(db.handle(), "SELECT created_at FROM measurement_datasets WHERE id = ?1");
    t.bind(1, d.id);
    if (t.step()) d.created_at = t.column_text(0);
    return d;
  });
}

std::optional<DatasetRecord> MeasurementDatasets::get(const std::string& name) {
  return db_.read([&](Connection& db) -> std::optional<DatasetRecord> {
    Statement q(db.handle(),
                "SELECT id, name, format, body, n, columns_json, created_at FROM "
                "measurement_datasets WHERE name = ?1");
    q.bind(1, name);
    if (!q.step()) return std::nullopt;
    return read_dataset(q, true);
  });
}

std::vector<DatasetRecord> MeasurementDatasets::list() {
  return db_.read([&](Connection& db) {
    Statement q(db.handle(),
                "SELECT id, name, format, '', n, columns_json, created_at FROM "
                "measurement_datasets ORDER BY id");
    std::vector<DatasetRecord> out;
    while (q.step()) out.push_back(read_dataset(q, false));
    return out;
  });
}

ExtensionRecord MeasurementDatasets::insert_extension(ModelVersionRecord* m, ExtensionRecord e) {
  return db_.with([&](Connection& db) {
    Transaction tx(db);
    insert_model_version_row(db, m);
    e.model_version_id = m->id;
    Statement q(db.handle(),
                sql_now("INSERT INTO model_extensions (dataset_id, baseline, term, "
                        "model_version_id, before_json, after_json, diagnosis_json, created_at) "
                        "VALUES (?1,?2,?3,?4,?5,?6,?7,$NOW)"));
    q.bind(1, e.dataset_id).bind(2, e.baseline).bind(3, e.term).bind(4, e.model_version_id);
    q.bind(5, e.before_json).bind(6, e.after_json).bind(7, e.diagnosis_json);
    q.run();
    e.id = db.last_insert_rowid();
    e.created_at = m->fitted_at;
    tx.commit();
    return e;
  });
}

std::vector<ExtensionRecord> MeasurementDatasets::list_extensions(std::int64_t dataset_id) {
  return db_.read([&](Connection& db) {
    Statement q(db.handle(),
                "SELECT id, dataset_id, baseline, term, model_version_id, before_json, "
                "after_json, diagnosis_json, created_at FROM model_extensions WHERE dataset_id = "
                "?1 ORDER BY id");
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
  });
}

}  // namespace repose::storage
