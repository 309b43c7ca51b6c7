#include "service/predict.hpp"

#include "service/error.hpp"

namespace repose::service {

Answering answering_model(App& app, const std::optional<std::string>& preset,
                          std::optional<std::int64_t> version, const std::string& fallback) {
  if (!version) {
    const std::string p = preset.value_or(fallback);
    return {app.models.get(p), p};
  }
  auto active = app.models.version(*version, app.store);
  if (!active) {
    throw Error(ErrorKind::kNotFound,
                "no model version " + std::to_string(*version) + " (see /v1/model/versions)",
                "model_version");
  }
  if (*version == 0) return {active, preset.value_or(fallback)};
  if (preset && *preset != active->preset) {
    throw Error(ErrorKind::kOutOfRange,
                "model_version " + std::to_string(*version) + " is a fit of preset " +
                    active->preset + ", not " + *preset,
                "model_version");
  }
  return {active, active->preset};
}

std::vector<storage::ModelVersionRecord> model_versions(App& app, const std::string& preset) {
  return app.store.model_versions().list(preset);
}

model::Prediction predict_point(const model::Model& m, const model::Observation& q,
                                const std::string& field, const std::string& where) {
  model::Prediction p = model::predict(m, q);
  if (const std::string why = model::physical_check(&p, q.froude); !why.empty())
    throw Error(ErrorKind::kNotPhysical, where + why, field);
  return p;
}

}  // namespace repose::service
