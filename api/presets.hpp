// The presets (fidelities: paper, quick, coarse, tiny) at the API's edge: the one builder of a
// preset parameter (whose values list is checked by the query and body readers, api/query.hpp,
// like every other enum), and the HTTP refusal of a job without a preset. Which preset a request
// gets when it names none, and what each costs, are the spec module's (spec/presets.hpp).
// Stateless; thread-safe.
#pragma once

#include <optional>
#include <string>

#include "api/error.hpp"
#include "api/param_doc.hpp"
#include "spec/presets.hpp"

namespace repose::api {

using spec::default_preset;
using spec::preset_costs_text;
using spec::PresetUse;

// A `preset` query parameter or body field: `description`, engine::preset_names() as its values,
// and the default of `use` (none: a filter, or a required field).
ParamDoc preset_param_doc(std::string description, std::optional<PresetUse> use,
                          bool required = false);

// The refusal of a job or sweep that names no preset: 400 bad_request naming `field`, listing
// every preset with its cost (spec::missing_preset_message).
ApiError missing_preset(const std::string& field);

}  // namespace repose::api
