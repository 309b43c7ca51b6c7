#include "service/refit/publish.hpp"

#include <nlohmann/json.hpp>

#include "model/model_json.hpp"

namespace repose::service {

Published publish_model(storage::Store& store, ModelRegistry& models, const model::Model& m,
                        const Publication& what) {
  const nlohmann::json doc = model::model_to_json(m);
  storage::ModelVersionRecord record;
  record.preset = what.preset;
  record.form = m.form.name;
  record.coefficients_json = doc.at("coefficients").dump();
  record.covariance_json = doc.at("covariance").dump();
  record.stderr_json = doc.at("stderr").dump();
  record.chi2_dof = m.stats.chi2_dof;
  record.n = what.n;
  record.domain_json = doc.at("domain").dump();
  record.result_ids = what.result_ids;
  record.model_json = doc.dump();

  Published out;
  if (what.extension) {
    out.extension = store.datasets().insert_extension(&record, *what.extension);
    out.version = record;
  } else {
    out.version = store.model_versions().insert(record);
  }
  // Served exactly as stored, so a restarted daemon answers the same.
  out.active = active_from_record(out.version);
  models.install(out.active);
  return out;
}

}  // namespace repose::service
