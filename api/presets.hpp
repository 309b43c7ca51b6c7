// The presets (fidelities: paper, quick, tiny) at the API's edge: the one table of which preset a
// request gets when it names none, and the one builder of a preset parameter, whose values list
// is checked by the query and body readers (api/query.hpp) like every other enum.
#pragma once

#include <optional>
#include <string>

#include "api/param_doc.hpp"

namespace repose::api {

// What a request names a preset for.
enum class PresetUse {
  kJob,    // a job or sweep to run: default quick (minutes on one core)
  kModel,  // predictions, model versions, diagnosis, extension: default paper (the paper's fit)
};

const char* default_preset(PresetUse use);

// A `preset` query parameter or body field: `description`, engine::preset_names() as its values,
// and the default of `use` (none: a filter, or a required field).
ParamDoc preset_param_doc(std::string description, std::optional<PresetUse> use,
                          bool required = false);

}  // namespace repose::api
