#include "service/model_registry.hpp"

#include <nlohmann/json.hpp>

#include "model/model_json.hpp"
#include "model/reference_models.hpp"

namespace repose::service {

std::shared_ptr<const ActiveModel> active_from_record(const storage::ModelVersionRecord& v) {
  auto active = std::make_shared<ActiveModel>();
  active->version = v.id;
  active->preset = v.preset;
  active->model = model::model_from_json(nlohmann::json::parse(v.model_json));
  active->fitted_at = v.fitted_at;
  return active;
}

ModelRegistry::ModelRegistry() {
  auto ref = std::make_shared<ActiveModel>();
  ref->version = 0;
  ref->preset = "paper";
  ref->model = *model::reference_model("paper");
  reference_ = std::move(ref);
}

std::shared_ptr<const ActiveModel> ModelRegistry::get(const std::string& preset) const {
  std::lock_guard lock(mutex_);
  auto it = by_preset_.find(preset);
  return it == by_preset_.end() ? reference_ : it->second;
}

std::shared_ptr<const ActiveModel> ModelRegistry::version(std::int64_t id,
                                                          storage::Store& store) const {
  if (id == 0) return reference_;
  {
    std::lock_guard lock(mutex_);
    if (auto it = by_version_.find(id); it != by_version_.end()) return it->second;
  }
  const auto record = store.model_versions().get(id);
  if (!record) return nullptr;
  auto active = active_from_record(*record);
  std::lock_guard lock(mutex_);
  return by_version_.emplace(id, std::move(active)).first->second;
}

void ModelRegistry::install(std::shared_ptr<const ActiveModel> model) {
  std::lock_guard lock(mutex_);
  by_preset_[model->preset] = std::move(model);
}

}  // namespace repose::service
