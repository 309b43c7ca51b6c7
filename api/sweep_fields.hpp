// The fields of a sweep's body (POST /v1/sweeps) as its handler reads them and the OpenAPI
// document lists them: n and seed of a drawn design, the design box's bounds (defaults
// model::DesignBox's, ranges the quantities' own), and the whole body's JSON Schema. Static
// data; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <vector>

#include "api/param_doc.hpp"
#include "model/design.hpp"

namespace repose::api {

const ParamDoc& sweep_n_field();
const ParamDoc& sweep_seed_field();

// One bound of the design box: its field and the DesignBox member it sets.
struct BoxField {
  ParamDoc doc;
  double model::DesignBox::*member;
};
const std::vector<BoxField>& box_fields();

nlohmann::json sweep_body_schema();

}  // namespace repose::api
