// The JSON Schemas of the spec documents (spec/spec_json.hpp), for the OpenAPI document and the
// job routes: generated from the field table the parser checks (types, ranges, open lower
// bounds, "inf" walls, enums, each number's value in every preset). Stateless; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

namespace repose::api {

// The spec document a client posts (a preset plus overrides), and what spec::spec_to_json writes.
nlohmann::json spec_json_schema();
nlohmann::json resolved_spec_json_schema();

}  // namespace repose::api
