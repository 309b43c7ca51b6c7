// The fill key: a hash of every spec field that shapes the settled bed, so that a bed can be
// cached and reused for any friction and speed. Generated from the field table: the fields whose
// role (engine::SpecRole, spec.hpp) is kFill or kFillStep. Pure; thread-safe.
#pragma once

#include <string>

#include "engine/drum/spec.hpp"

namespace repose::engine {

// Hash (hex) of the fill inputs; equal keys give equal beds. Its text ("fill-v2;D=...;L=...;")
// follows spec_fields()' order and is part of the bed-cache format: change it only with a new
// "fill-vN" prefix.
std::string fill_key(const DrumSpec& spec);

}  // namespace repose::engine
