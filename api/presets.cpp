#include "api/presets.hpp"

#include "engine/drum/spec.hpp"

namespace repose::api {

ParamDoc preset_param_doc(std::string description, std::optional<PresetUse> use, bool required) {
  ParamDoc p{.name = "preset",
             .required = required,
             .description = std::move(description),
             .values = engine::preset_names()};
  if (use && default_preset(*use)) p.fallback = default_preset(*use);
  return p;
}

ApiError missing_preset(const std::string& field) {
  return ApiError(400, "bad_request", spec::missing_preset_message(field), field);
}

}  // namespace repose::api
