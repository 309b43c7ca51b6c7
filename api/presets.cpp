#include "api/presets.hpp"

#include "engine/drum/spec.hpp"

namespace repose::api {

const char* default_preset(PresetUse use) {
  switch (use) {
    case PresetUse::kJob:
      return "quick";
    case PresetUse::kModel:
      return "paper";
  }
  return "paper";
}

ParamDoc preset_param_doc(std::string description, std::optional<PresetUse> use, bool required) {
  ParamDoc p{.name = "preset",
             .required = required,
             .description = std::move(description),
             .values = engine::preset_names()};
  if (use) p.fallback = default_preset(*use);
  return p;
}

}  // namespace repose::api
