// ModelRegistry: the model each preset (fidelity) answers predictions with, swapped atomically
// when a refit lands. Version 0 is the built-in `paper` reference model, used for a preset until
// a fit of that preset's own results exists. Thread-safe: readers get a shared snapshot that stays
// valid while a refit replaces it. Any version can also be fetched by id, to pin predictions.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "model/fitted_model.hpp"
#include "storage/store.hpp"

namespace repose::service {

struct ActiveModel {
  std::int64_t version = 0;  // model_versions.id, 0 for the reference model
  std::string preset;
  model::Model model;
  std::string fitted_at;  // empty for the reference model
};

// A stored model version as the registry serves it (throws when its JSON is unreadable).
std::shared_ptr<const ActiveModel> active_from_record(const storage::ModelVersionRecord& v);

class ModelRegistry {
 public:
  ModelRegistry();
  // The model for a preset: its newest fit, or the reference model (version 0).
  std::shared_ptr<const ActiveModel> get(const std::string& preset) const;
  // One version, for predictions pinned to it: 0 is the reference model, others are read from
  // the store once and kept (versions never change). Null when the store has no such version.
  std::shared_ptr<const ActiveModel> version(std::int64_t id, storage::Store& store) const;
  std::shared_ptr<const ActiveModel> reference() const { return reference_; }
  void install(std::shared_ptr<const ActiveModel> model);

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const ActiveModel> reference_;
  std::map<std::string, std::shared_ptr<const ActiveModel>> by_preset_;
  mutable std::map<std::int64_t, std::shared_ptr<const ActiveModel>> by_version_;
};

}  // namespace repose::service
