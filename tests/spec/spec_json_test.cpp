// The one spec parser (CLI, POST /v1/jobs and the executors): presets, overrides, "inf", unknown
// fields, ranges named in the error, and a lossless round trip through spec_to_json.
#include "spec/spec_json.hpp"

#include "spec/spec_hash.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace repose::spec {
namespace {

using nlohmann::json;

TEST(SpecJson, PresetThenOverrides) {
  engine::DrumSpec s;
  ASSERT_FALSE(spec_from_json({{"preset", "paper"}, {"mu_s", 0.3}, {"rpm", 5}}, &s));
  EXPECT_EQ(s.mu_s, 0.3);
  EXPECT_EQ(s.rpm, 5);
  EXPECT_FALSE(s.periodic_axial);
  EXPECT_TRUE(std::isinf(s.cylinder_mu_s));
  ASSERT_FALSE(spec_from_json({{"preset", "quick"}, {"end_wall_mu_s", "inf"}}, &s));
  EXPECT_TRUE(s.periodic_axial);
  EXPECT_TRUE(std::isinf(s.end_wall_mu_s));
}

TEST(SpecJson, ErrorsNameTheFieldAndRange) {
  engine::DrumSpec s;
  auto e = spec_from_json({{"preset", "tiny"}, {"mu_s", -0.1}}, &s);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, "mu_s");
  EXPECT_TRUE(e->out_of_range);
  EXPECT_NE(e->message.find("[0, 10]"), std::string::npos) << e->message;
  e = spec_from_json({{"preset", "tiny"}, {"rpm", "fast"}}, &s);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, "rpm");
  EXPECT_FALSE(e->out_of_range);
  e = spec_from_json({{"preset", "tiny"}, {"colour", 1}}, &s);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, "colour");
  e = spec_from_json({{"preset", "huge"}}, &s);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, "preset");
  e = spec_from_json({{"preset", "paper"}, {"max_particles", 1000}}, &s);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, "fill_fraction");  // the paper drum needs ~25.8k particles
  e = spec_from_json({{"preset", "tiny"}, {"duration_s", 1e6}}, &s);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, "duration_s");
  e = spec_from_json({{"preset", "tiny"}, {"mu_r", std::nan("")}}, &s);
  ASSERT_TRUE(e);
  // quick's two-turn floor is 120 s at 1 rpm, past its 60 s bound: a 422 naming the floor.
  e = spec_from_json({{"preset", "quick"}, {"rpm", 1}}, &s);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, "steady_window_turns");
  EXPECT_TRUE(e->out_of_range);
  EXPECT_NE(e->message.find("below max_duration_s x rpm / 60 (1)"), std::string::npos)
      << e->message;
  EXPECT_FALSE(spec_from_json({{"preset", "quick"}, {"rpm", 1}, {"max_duration_s", 200}}, &s));
  // A spin-up that leaves no room for coarse's 6 s window within its 40 s: a 422 naming it.
  e = spec_from_json({{"preset", "coarse"}, {"rpm", 20}, {"spin_up_s", 35}}, &s);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, "spin_up_s");
  EXPECT_TRUE(e->out_of_range);
  EXPECT_NE(e->message.find("below max_duration_s minus the steady window (34)"), std::string::npos)
      << e->message;
  EXPECT_FALSE(spec_from_json({{"preset", "coarse"}, {"rpm", 20}, {"spin_up_s", 33}}, &s));
}

TEST(SpecJson, EachModeWritesOnlyItsOwnStoppingFields) {
  engine::DrumSpec s;
  ASSERT_FALSE(spec_from_json({{"preset", "quick"}}, &s));
  json j = spec_to_json(s);
  for (const char* k :
       {"steady_window_s", "steady_window_turns", "max_duration_s", "steady_sem_deg", "spin_up_s"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_FALSE(j.contains("duration_s"));
  ASSERT_FALSE(spec_from_json({{"preset", "paper"}}, &s));
  j = spec_to_json(s);
  EXPECT_FALSE(j.contains("steady_window_turns"));
  EXPECT_FALSE(j.contains("spin_up_s"));
  EXPECT_TRUE(j.contains("stats_from_s"));
}

TEST(SpecJson, RoundTripKeepsEveryFieldAndHash) {
  engine::DrumSpec a;
  ASSERT_FALSE(spec_from_json({{"preset", "quick"},
                               {"mu_s", 0.45},
                               {"seed", 9},
                               {"modulus_convention", "physical"},
                               {"mode", "fixed"}},
                              &a));
  json j = spec_to_json(a);
  EXPECT_EQ(j["contact_law"]["name"], "hertz-mindlin-rolling");
  engine::DrumSpec b;
  ASSERT_FALSE(spec_from_json(j, &b));
  EXPECT_EQ(spec_hash(a), spec_hash(b));
  b.mu_s = 0.46;
  EXPECT_NE(spec_hash(a), spec_hash(b));
}

}  // namespace
}  // namespace repose::spec
