#include "engine/drum/fill_key.hpp"

#include <cstdio>

#include "engine/drum/time_step.hpp"
#include "engine/fnv1a.hpp"

namespace repose::engine {
namespace {

// Appends "name=value;", the value in %.17g (every bit of it).
void append(std::string& key, const std::string& name, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s=%.17g;", name.c_str(), v);
  key += buf;
}

// The fill key's term of a kFill field: its fill_name and value (a flag or an enum as 0 or 1, the
// PSD as one psd_d and psd_p pair per point of the table the run uses).
void append_field(std::string& key, const SpecField& f, const DrumSpec& s) {
  switch (f.kind) {
    case SpecField::Kind::kBool:
      append(key, f.fill_name, s.periodic_axial ? 1 : 0);
      return;
    case SpecField::Kind::kModulusConvention:
      append(key, f.fill_name, s.modulus_convention == ModulusConvention::kPhysical ? 1 : 0);
      return;
    case SpecField::Kind::kAorMode:
      append(key, f.fill_name, s.mode == AorMode::kAuto ? 1 : 0);
      return;
    case SpecField::Kind::kPsd:
      for (const PsdPoint& q : s.psd_points()) {
        append(key, std::string(f.fill_name) + "_d", q.diameter_m);
        append(key, std::string(f.fill_name) + "_p", q.cumulative_volume);
      }
      return;
    case SpecField::Kind::kNumber:
    case SpecField::Kind::kInteger:
    case SpecField::Kind::kFriction:
      append(key, f.fill_name, f.get(s));
      return;
  }
}

}  // namespace

std::string fill_key(const DrumSpec& s) {
  std::string key = "fill-v2;";
  bool step_written = false;
  for (const SpecField& f : spec_fields()) {
    if (f.role == SpecRole::kFill) {
      append_field(key, f, s);
    } else if (f.role == SpecRole::kFillStep && !step_written) {
      append(key, "dt", run_time_step(s));
      step_written = true;
    }
  }
  return fnv1a_hex(key);
}

}  // namespace repose::engine
