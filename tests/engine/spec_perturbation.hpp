// Test helpers for the field table's roles: the roles each DrumSpec field must have, written
// down here independently of engine::spec_fields(), a preset, and a spec that differs from
// another in one field only.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "engine/drum/spec.hpp"

namespace repose::engine::spec_test {

// The fields of one run alone: at their defaults in the branch key, not in the fill key.
// (sample_interval_s is none: the time step is a whole fraction of it, and the bed is settled
// with that step.)
inline const std::set<std::string> kRunFields = {"mu_s",
                                                 "mu_r",
                                                 "rpm",
                                                 "mode",
                                                 "duration_s",
                                                 "stats_from_s",
                                                 "steady_window_s",
                                                 "max_duration_s",
                                                 "steady_sem_deg",
                                                 "steady_window_turns",
                                                 "spin_up_s"};
// The fields in the branch key but not the fill key.
inline const std::set<std::string> kBranchOnlyFields = {"max_particles"};

// The preset `name` (a test failure when there is none).
inline DrumSpec named_preset(const char* name) {
  DrumSpec s;
  EXPECT_TRUE(preset_spec(name, &s)) << name;
  return s;
}

// `base` with field f changed (a number by a quarter, an integer by one, a flag or an enum to
// its other value, the PSD to another table).
inline DrumSpec perturbed(const DrumSpec& base, const SpecField& f) {
  DrumSpec s = base;
  switch (f.kind) {
    case SpecField::Kind::kBool:
      s.periodic_axial = !s.periodic_axial;
      break;
    case SpecField::Kind::kAorMode:
      s.mode = s.mode == AorMode::kFixed ? AorMode::kAuto : AorMode::kFixed;
      break;
    case SpecField::Kind::kModulusConvention:
      s.modulus_convention = s.modulus_convention == ModulusConvention::kLiteral
                                 ? ModulusConvention::kPhysical
                                 : ModulusConvention::kLiteral;
      break;
    case SpecField::Kind::kPsd:
      s.psd = {{0.7e-3, 0.1}, {1.1e-3, 0.5}, {1.4e-3, 1.0}};
      break;
    case SpecField::Kind::kInteger:
      f.set(s, f.get(s) + 1);
      break;
    case SpecField::Kind::kNumber:
    case SpecField::Kind::kFriction: {
      const double v = f.get(s);
      f.set(s, std::isinf(v) ? 0.5 : v == 0.0 ? 1e-5 : 1.25 * v);
      break;
    }
  }
  return s;
}

}  // namespace repose::engine::spec_test
