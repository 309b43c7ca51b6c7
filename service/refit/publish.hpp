// The one way a model version comes into service, for the refit loop and the closed loop alike:
// the model is stored as a new model version (with the closed loop's extension record in the
// same transaction when one is given), then installed in the registry, so predictions switch to
// it atomically. The registry serves the stored version (what a restarted daemon reads back).
// Thread-safe (Store and ModelRegistry are).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/fitted_model.hpp"
#include "service/model_registry.hpp"
#include "storage/store.hpp"

namespace repose::service {

struct Publication {
  std::string preset;                     // the fidelity that answers with it from now on
  std::int64_t n = 0;                     // observations it was fitted to
  std::vector<std::int64_t> result_ids;   // the stored results it was fitted to (may be empty)
  const storage::ExtensionRecord* extension = nullptr;  // closed loop: stored alongside
};

struct Published {
  std::shared_ptr<const ActiveModel> active;  // what the preset answers with now
  storage::ModelVersionRecord version;        // as stored (id, fitted_at)
  storage::ExtensionRecord extension;         // as stored, when one was given
};

Published publish_model(storage::Store& store, ModelRegistry& models, const model::Model& m,
                        const Publication& what);

}  // namespace repose::service
