// Settling: fill a drum at rest with the spec's particles and let them settle until the bed's
// kinetic energy is negligible against its elastic energy, giving the bed every run of the same
// fill inputs starts from. Runs on the calling thread plus control.threads OpenMP threads;
// different calls may run concurrently.
#pragma once

#include <string>

#include "engine/drum/control.hpp"
#include "engine/drum/settled_bed.hpp"
#include "engine/drum/spec.hpp"

namespace repose::engine {

struct SettleResult {
  RunStatus status = RunStatus::kDone;  // kDone, kCancelled, kUnstable or kInvalid
  std::string error;
  SettledBed bed;
  double wall_time_s = 0.0;
};

// Fills and settles a bed for spec with the drum at rest (control.settled_bed is ignored).
SettleResult settle_bed(const DrumSpec& spec, const RunControl& control);

}  // namespace repose::engine
