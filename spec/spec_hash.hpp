// The identities of a spec that the stores find things by: the spec hash (a stored job, its
// de-duplication) and the branch key (the folder of stored flows a warm start rotates on from).
// Both are generated from the field table's roles (engine::SpecRole); the fill key, the third, is
// engine::fill_key. Their text is part of the stores' format. Pure; thread-safe.
#pragma once

#include <string>

#include "engine/drum/spec.hpp"

namespace repose::spec {

// Canonical hash (hex) of a resolved spec (spec_to_json's document): every field, the engine
// version and the contact law.
std::string spec_hash(const engine::DrumSpec& spec);

// The warm-start branch of a spec: "branch-" and the hash of the spec with its run fields
// (SpecRole::kRun: friction, speed and stopping) at their defaults. A flow left by a run of one
// spec can be rotated on under any other spec of its branch.
std::string branch_key(const engine::DrumSpec& spec);

}  // namespace repose::spec
