#include "api/model_registry.hpp"

#include "model/reference_models.hpp"

namespace repose::api {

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

void ModelRegistry::install(std::shared_ptr<const ActiveModel> model) {
  std::lock_guard lock(mutex_);
  by_preset_[model->preset] = std::move(model);
}

}  // namespace repose::api
