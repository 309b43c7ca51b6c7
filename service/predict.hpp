// The prediction use cases: which stored model answers a request (a pinned version, or the
// preset's current one), and the model's AoR at one point refused where it is not physical.
// Read-only; thread-safe as the App's store and model registry are.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/observation.hpp"
#include "model/predict.hpp"
#include "service/app.hpp"
#include "storage/records.hpp"

namespace repose::service {

// The model a request is answered with and the preset it answers for.
struct Answering {
  std::shared_ptr<const ActiveModel> active;
  std::string preset;
};

// A pinned `version` (0: the paper model) when given, else the current model of `preset` (or of
// `fallback` when none is named). kNotFound (field model_version) for an unknown version;
// kOutOfRange when a pinned fit is of another preset than the one named.
Answering answering_model(App& app, const std::optional<std::string>& preset,
                          std::optional<std::int64_t> version, const std::string& fallback);

// The stored model versions of `preset` (every preset's when empty), oldest first.
std::vector<storage::ModelVersionRecord> model_versions(App& app, const std::string& preset);

// The model's prediction at q; kNotPhysical naming `field` (the message prefixed by `where`)
// when it is not physical there (model::physical_check).
model::Prediction predict_point(const model::Model& m, const model::Observation& q,
                                const std::string& field, const std::string& where = {});

}  // namespace repose::service
