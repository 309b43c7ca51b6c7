// Building a measured dataset from parsed columns: required columns, derived Froude number,
// covariates found without a list of names, labels kept, and bad input named by column and line.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "model/effects.hpp"
#include "model/measurements.hpp"

namespace repose::model {
namespace {

MeasurementColumns small() {
  MeasurementColumns c;
  c.numeric_names = {"rpm", "aor_deg", "mu_s", "mu_r", "humidity", "flow_gap_mm"};
  c.numeric = {{5, 10, 20, 30},          {37, 38, 40, 42}, {0.8, 0.8, 0.8, 0.8},
               {0.35, 0.35, 0.35, 0.35}, {30, 40, 50, 60}, {2, 2, 2, 2}};
  c.label_names = {"operator"};
  c.labels = {{"ann", "bob", "ann", "bob"}};
  return c;
}

std::string error_of(const MeasurementColumns& c, const MeasurementDefaults& d = {}) {
  try {
    measurements_from_columns(c, d);
  } catch (const MeasurementError& e) {
    return e.what();
  }
  return "";
}

TEST(Measurements, DerivesFroudeAndFindsCovariates) {
  const MeasurementSet s = measurements_from_columns(small());
  ASSERT_EQ(s.size(), 4u);
  // Table 3 of the paper: 20 rpm in the 0.14 m drum is Fr = 0.1769.
  EXPECT_NEAR(s.rows[2].froude, 0.1769, 1e-4);
  EXPECT_EQ(s.covariates, (std::vector<std::string>{"humidity", "flow_gap_mm"}));
  EXPECT_EQ(s.labels.at("operator")[1], "bob");
  EXPECT_FALSE(s.sd_given);
  EXPECT_DOUBLE_EQ(s.rows[3].covariates.at("humidity"), 60.0);
  std::vector<std::string> skipped;
  const auto cands = generate_candidates(s, {}, &skipped);
  EXPECT_EQ(skipped, (std::vector<std::string>{"mu_s", "mu_r", "drum_diameter_m", "flow_gap_mm"}));
  std::vector<std::string> terms;
  for (const auto& c : cands) terms.push_back(c.term);
  EXPECT_EQ(terms, (std::vector<std::string>{
                       "linear(humidity)", "square(froude)", "square(humidity)", "hinge(froude)",
                       "hinge_below(froude)", "hinge(humidity)", "hinge_below(humidity)"}));
}

TEST(Measurements, HingeKneesAreTheDecilesWithTwoRowsActive) {
  // humidity 30, 40, 50, 60: its p-quantile is 30 + 30 p, so the deciles are 33, 36, ..., 57. A
  // hinge above x0 needs two rows above it (x0 < 50), its mirror two below (x0 > 40).
  const MeasurementSet s = measurements_from_columns(small());
  const auto cands = generate_candidates(s, {}, nullptr);
  auto find = [&](const std::string& term) {
    for (const auto& c : cands)
      if (c.term == term) return c;
    ADD_FAILURE() << "no candidate " << term;
    return EffectCandidate{};
  };
  const EffectCandidate above = find("hinge(humidity)");
  const EffectCandidate below = find("hinge_below(humidity)");
  const std::vector<double> want_above = {33, 36, 39, 42, 45, 48};
  const std::vector<double> want_below = {42, 45, 48, 51, 54, 57};
  ASSERT_EQ(above.knees.size(), want_above.size());
  ASSERT_EQ(below.knees.size(), want_below.size());
  for (std::size_t i = 0; i < want_above.size(); ++i) {
    EXPECT_NEAR(above.knees[i], want_above[i], 1e-9);
    EXPECT_NEAR(below.knees[i], want_below[i], 1e-9);
  }
  EXPECT_EQ(above.tests(), 6u);  // each knee is a test in the family-wise bound
  EXPECT_EQ(find("linear(humidity)").tests(), 1u);
  EXPECT_EQ(above.form_term.kind, TermKind::kHinge);
  EXPECT_EQ(below.form_term.kind, TermKind::kHingeBelow);
  // A square reads the variable about its mean, 45.
  EXPECT_DOUBLE_EQ(find("square(humidity)").form_term.x0, 45.0);
  CandidateOptions no_hinges;
  no_hinges.hinges = false;
  for (const auto& c : generate_candidates(s, no_hinges, nullptr))
    EXPECT_TRUE(c.knees.empty()) << c.term;
}

TEST(Measurements, CompoundCandidatesForEveryPair) {
  MeasurementColumns c = small();
  c.numeric[5] = {1, 2, 3, 5};
  c.numeric_names.push_back("offset_mm");  // crosses zero: never a divisor
  c.numeric.push_back({-1, 0, 1, 2});
  const MeasurementSet s = measurements_from_columns(c);
  std::vector<std::string> terms;
  for (const auto& e : generate_candidates(s, {}, nullptr)) terms.push_back(e.term);
  const std::vector<std::string> want = {"linear(humidity)",
                                         "linear(flow_gap_mm)",
                                         "linear(offset_mm)",
                                         "square(froude)",
                                         "square(humidity)",
                                         "square(flow_gap_mm)",
                                         "square(offset_mm)",
                                         "product(humidity,flow_gap_mm)",
                                         "ratio(humidity,flow_gap_mm)",
                                         "ratio(flow_gap_mm,humidity)",
                                         "product(humidity,offset_mm)",
                                         "ratio(offset_mm,humidity)",
                                         "product(flow_gap_mm,offset_mm)",
                                         "ratio(offset_mm,flow_gap_mm)",
                                         "hinge(froude)",
                                         "hinge_below(froude)",
                                         "hinge(humidity)",
                                         "hinge_below(humidity)",
                                         "hinge(flow_gap_mm)",
                                         "hinge_below(flow_gap_mm)",
                                         "hinge(offset_mm)",
                                         "hinge_below(offset_mm)"};
  EXPECT_EQ(terms, want);
  CandidateOptions fixed;
  fixed.scale_held = true;
  fixed.slope_held = true;
  fixed.compounds = false;
  fixed.hinges = false;
  terms.clear();
  for (const auto& e : generate_candidates(s, fixed, nullptr)) terms.push_back(e.term);
  EXPECT_EQ(terms, (std::vector<std::string>{"scale", "linear(humidity)", "linear(flow_gap_mm)",
                                             "linear(offset_mm)", "slope(froude)", "square(froude)",
                                             "square(humidity)", "square(flow_gap_mm)",
                                             "square(offset_mm)"}));
}

TEST(Measurements, FroudeColumnAndDefaults) {
  MeasurementColumns c;
  c.numeric_names = {"froude", "aor_deg"};
  c.numeric = {{0.0442, 0.2654}, {37.0, 42.0}};
  EXPECT_NE(error_of(c).find("missing column 'mu_s'"), std::string::npos);
  const MeasurementSet s = measurements_from_columns(c, {.mu_s = 0.8, .mu_r = 0.35});
  EXPECT_DOUBLE_EQ(s.rows[1].froude, 0.2654);
  EXPECT_DOUBLE_EQ(s.rows[1].mu_r, 0.35);
  EXPECT_FALSE(s.rpm_given);
}

TEST(Measurements, BadInputNamesColumnAndLine) {
  MeasurementColumns c = small();
  c.numeric_names[1] = "angle";
  EXPECT_NE(error_of(c).find("missing required column 'aor_deg'"), std::string::npos);

  c = small();
  c.numeric_names[0] = "speed";
  EXPECT_NE(error_of(c).find("'rpm' (or 'froude')"), std::string::npos);

  c = small();
  c.numeric[4][2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(c).find("column 'humidity', line 4"), std::string::npos) << error_of(c);

  c = small();
  c.source_line = {10, 11, 12, 14};
  c.numeric[1][3] = 95.0;
  const std::string e = error_of(c);
  EXPECT_NE(e.find("column 'aor_deg', line 14"), std::string::npos) << e;
  // The one wording of a range error, with the range of quantities/input_ranges.hpp.
  EXPECT_NE(e.find("aor_deg = 95 is outside the allowed range (0, 90)"), std::string::npos) << e;

  c = small();
  c.numeric_names.push_back("aor_sd_deg");
  c.numeric.push_back({0.3, 0.0, 0.3, 0.3});
  EXPECT_NE(error_of(c).find("column 'aor_sd_deg', line 3"), std::string::npos);

  c = small();
  c.numeric_names.push_back("froude");
  c.numeric.push_back({0.0442, 0.0885, 0.1769, 0.3});
  EXPECT_NE(error_of(c).find("column 'rpm', line 5"), std::string::npos) << error_of(c);

  c = small();
  c.label_names.push_back("mu_r");
  c.labels.push_back({"x", "y", "z", "w"});
  c.numeric_names.erase(c.numeric_names.begin() + 3);
  c.numeric.erase(c.numeric.begin() + 3);
  EXPECT_NE(error_of(c).find("'mu_r' must be numeric"), std::string::npos);
}

}  // namespace
}  // namespace repose::model
