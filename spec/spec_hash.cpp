#include "spec/spec_hash.hpp"

#include "engine/fnv1a.hpp"
#include "spec/spec_json.hpp"

namespace repose::spec {

std::string spec_hash(const engine::DrumSpec& s) {
  return engine::fnv1a_hex(spec_to_json(s).dump());
}

std::string branch_key(const engine::DrumSpec& s) {
  const engine::DrumSpec defaults;
  engine::DrumSpec b = s;
  for (const engine::SpecField& f : engine::spec_fields())
    if (f.role == engine::SpecRole::kRun) f.copy(defaults, b);
  return "branch-" + spec_hash(b);
}

}  // namespace repose::spec
