// DrumSpec::validate(): every preset is valid, and a broken invariant comes back naming the
// field, what it may be and a sentence with both.
#include "engine/drum/spec.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace repose::engine {
namespace {

// The first fault of the tiny preset after `edit` (a default error when there is none).
template <class Edit>
DrumSpecError fault_after(Edit edit) {
  DrumSpec s;
  EXPECT_TRUE(preset_spec("tiny", &s));
  edit(s);
  const std::optional<DrumSpecError> e = s.validate();
  EXPECT_TRUE(e);
  return e.value_or(DrumSpecError{});
}

TEST(DrumSpec, PresetsAreValid) {
  for (const std::string& name : preset_names()) {
    DrumSpec s;
    ASSERT_TRUE(preset_spec(name, &s));
    EXPECT_FALSE(s.validate()) << name << ": " << s.validate()->message;
  }
  DrumSpec s;
  preset_spec("tiny", &s);
  s.end_wall_mu_s = kInfinity;  // walls may be infinitely rough
  EXPECT_FALSE(s.validate());
}

TEST(DrumSpec, OutOfRangeNamesTheFieldAndRange) {
  const DrumSpecError rpm = fault_after([](DrumSpec& s) { s.rpm = 0.0; });
  EXPECT_EQ(rpm.field, "rpm");
  EXPECT_EQ(rpm.allowed, "[0.1, 200]");
  EXPECT_EQ(rpm.message, "rpm = 0 is outside the allowed range [0.1, 200]");
  EXPECT_EQ(fault_after([](DrumSpec& s) { s.mu_r = std::nan(""); }).field, "mu_r");
  EXPECT_EQ(fault_after([](DrumSpec& s) { s.mu_s = kInfinity; }).field, "mu_s");
  EXPECT_EQ(fault_after([](DrumSpec& s) { s.drum_length_m = 0.002; }).allowed, "(0.002, 2]");
  EXPECT_EQ(fault_after([](DrumSpec& s) { s.max_particles = 0; }).allowed, "[1, 300000]");
  EXPECT_EQ(fault_after([](DrumSpec& s) { s.cylinder_mu_r = 11.0; }).allowed, "[0, 10] or \"inf\"");
}

TEST(DrumSpec, CrossFieldInvariants) {
  const DrumSpecError window = fault_after([](DrumSpec& s) {
    s.mode = AorMode::kFixed;
    s.duration_s = 2.0;
    s.stats_from_s = 2.0;
  });
  EXPECT_EQ(window.field, "stats_from_s");
  EXPECT_EQ(window.message, "stats_from_s must be below duration_s (2)");
  EXPECT_EQ(fault_after([](DrumSpec& s) { s.steady_window_s = s.max_duration_s; }).field,
            "steady_window_s");
  EXPECT_EQ(fault_after([](DrumSpec& s) { s.psd = {{1e-3, 0.5}, {0.9e-3, 0.7}}; }).field, "psd");
  const DrumSpecError fill = fault_after([](DrumSpec& s) { s.max_particles = 10; });
  EXPECT_EQ(fill.field, "fill_fraction");
  EXPECT_NE(fill.message.find("more than max_particles = 10"), std::string::npos) << fill.message;
}

TEST(DrumSpec, FieldTableCoversTheNumbersWithAccessors) {
  DrumSpec s;
  preset_spec("tiny", &s);
  int numeric = 0;
  for (const SpecField& f : spec_fields()) {
    const bool is_numeric = f.kind == SpecField::Kind::kNumber ||
                            f.kind == SpecField::Kind::kInteger ||
                            f.kind == SpecField::Kind::kFriction;
    EXPECT_EQ(is_numeric, f.get != nullptr && f.set != nullptr) << f.name;
    if (!is_numeric) continue;
    ++numeric;
    f.set(s, f.get(s));  // a round trip leaves the spec valid
  }
  EXPECT_EQ(numeric, 36);
  EXPECT_FALSE(s.validate());
}

}  // namespace
}  // namespace repose::engine
