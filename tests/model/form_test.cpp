#include "model/form.hpp"

#include <gtest/gtest.h>

#include "model/model_json.hpp"
#include "model/reference_models.hpp"

namespace repose::model {
namespace {

Form extended_form() {
  Form f = base_form();
  f.name = "paper-eq3+test";
  f.version = 2;
  f.terms.push_back({"k_len", TermKind::kLinear, "drum_length_m", 0.18, "", 0.0});
  f.terms.push_back({"k_fr2", TermKind::kSquare, "froude", 0.0, "", 0.0});
  f.terms.push_back({"k_prod", TermKind::kProduct, "humidity", 0.5, "mu_s", 0.0});
  f.terms.push_back({"k_ratio", TermKind::kRatio, "mu_r", 0.0, "mu_s", 0.0});
  return f;
}

Observation sample() {
  Observation o;
  o.froude = 0.17;
  o.mu_s = 0.6;
  o.mu_r = 0.3;
  o.covariates["drum_length_m"] = 0.25;
  o.covariates["humidity"] = 0.4;
  return o;
}

TEST(Froude, ReproducesPaperTable3) {
  EXPECT_NEAR(froude_from_rpm(5, 0.14), 0.0442, 5e-5);
  EXPECT_NEAR(froude_from_rpm(10, 0.14), 0.0885, 5e-5);
  EXPECT_NEAR(froude_from_rpm(20, 0.14), 0.1769, 5e-5);
  EXPECT_NEAR(froude_from_rpm(30, 0.14), 0.2654, 5e-5);
  EXPECT_NEAR(rpm_from_froude(froude_from_rpm(17.3, 0.3), 0.3), 17.3, 1e-12);
}

TEST(Froude, AGivenRpmReadsBackAsGivenUntilTheConditionMoves) {
  Observation o;
  o.froude = froude_from_rpm(5.0, 0.14);
  EXPECT_NE(rpm_from_froude(o.froude, 0.14), 5.0);  // the round trip: 4.999999999999999
  o.rpm = 5.0;
  EXPECT_EQ(*variable(o, "rpm"), 5.0);
  // A copy moved to another drum or speed reads the rpm of its own froude.
  o.drum_diameter_m = 0.5;
  EXPECT_DOUBLE_EQ(*variable(o, "rpm"), rpm_from_froude(o.froude, 0.5));
  o.drum_diameter_m = 0.14;
  o.froude *= 2;
  EXPECT_DOUBLE_EQ(*variable(o, "rpm"), rpm_from_froude(o.froude, 0.14));
}

TEST(Form, BaseFormMatchesEquation3ByHand) {
  const Eigen::VectorXd p = paper_coefficients();
  Observation o = sample();
  const double s2 = 0.36;
  const double expected =
      19.07 * (1 + 0.82 * 0.17) * (1 + 1.37 * s2 * (0.3 + 0.11) / ((s2 + 0.02) * (0.3 + 0.35)));
  EXPECT_NEAR(evaluate(base_form(), std::span<const double>(p.data(), 6), o), expected, 1e-12);
}

TEST(Form, AnalyticGradientMatchesFiniteDifferences) {
  const Form f = extended_form();
  ASSERT_EQ(validate(f), "");
  ASSERT_EQ(parameter_count(f), 10u);
  std::vector<double> p = {19.07, 0.82, 0.11, 0.35, 0.02, 1.37, 0.3, -0.5, 0.2, 0.1};
  std::vector<double> g(p.size());
  const Observation o = sample();
  evaluate(f, p, o, g);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(p[i]));
    auto q = p;
    q[i] += h;
    const double up = evaluate(f, q, o);
    q[i] -= 2 * h;
    const double down = evaluate(f, q, o);
    EXPECT_NEAR(g[i], (up - down) / (2 * h), 1e-5 * std::max(1.0, std::abs(g[i]))) << "param " << i;
  }
}

TEST(Form, TermsMultiplyTheBase) {
  Form f = base_form();
  f.terms.push_back({"k_len", TermKind::kLinear, "drum_length_m", 0.18, "", 0.0});
  std::vector<double> p = {19.07, 0.82, 0.11, 0.35, 0.02, 1.37, 2.0};
  const Observation o = sample();
  const double base = evaluate(base_form(), std::span<const double>(p.data(), 6), o);
  EXPECT_NEAR(evaluate(f, p, o), base * (1 + 2.0 * (0.25 - 0.18)), 1e-12);
}

TEST(Form, HingesActOnOneSideOfTheKneeOnly) {
  // drum_length_m = 0.25: above a knee at 0.20 the hinge is 1 + k (0.25 - 0.20), below a knee
  // at 0.30 it is 1; the mirror the other way round.
  Form f = base_form();
  f.terms.push_back({"k_up", TermKind::kHinge, "drum_length_m", 0.20, "", 0.0});
  f.terms.push_back({"k_dn", TermKind::kHingeBelow, "drum_length_m", 0.30, "", 0.0});
  std::vector<double> p = {19.07, 0.82, 0.11, 0.35, 0.02, 1.37, 2.0, 3.0};
  const Observation o = sample();
  const double base = evaluate(base_form(), std::span<const double>(p.data(), 6), o);
  EXPECT_NEAR(evaluate(f, p, o), base * (1 + 2.0 * 0.05) * (1 + 3.0 * 0.05), 1e-12);
  f.terms[0].x0 = 0.30;  // now below the hinge's knee: flat
  f.terms[1].x0 = 0.20;  // above the mirror's knee: flat
  EXPECT_NEAR(evaluate(f, p, o), base, 1e-12);
  // The JSON round trip keeps the kinds and knees.
  const Form back = form_from_json(form_to_json(f));
  ASSERT_EQ(back.terms.size(), 2u);
  EXPECT_EQ(back.terms[0].kind, TermKind::kHinge);
  EXPECT_EQ(back.terms[1].kind, TermKind::kHingeBelow);
  EXPECT_DOUBLE_EQ(back.terms[1].x0, 0.20);
  EXPECT_NE(describe(f).find("max(0, drum_length_m - 0.3)"), std::string::npos) << describe(f);
}

TEST(Form, MissingVariableThrowsNamingIt) {
  Form f = base_form();
  f.terms.push_back({"k_h", TermKind::kLinear, "humidity", 0.0, "", 0.0});
  std::vector<double> p = {19.07, 0.82, 0.11, 0.35, 0.02, 1.37, 1.0};
  Observation o;
  o.froude = 0.1;
  o.mu_s = 0.5;
  o.mu_r = 0.5;
  try {
    evaluate(f, p, o);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("humidity"), std::string::npos);
  }
}

TEST(Form, ValidateRejectsBadTerms) {
  Form f = base_form();
  f.terms.push_back({"b", TermKind::kLinear, "humidity", 0.0, "", 0.0});
  EXPECT_NE(validate(f), "");
  f.terms = {{"k", TermKind::kRatio, "humidity", 0.0, "", 0.0}};
  EXPECT_NE(validate(f), "");
  f.terms = {{"", TermKind::kLinear, "humidity", 0.0, "", 0.0}};
  EXPECT_NE(validate(f), "");
}

TEST(Form, AnOffsetShiftsTheProductByItsCoefficient) {
  Form f = base_form();
  f.terms.push_back({"k_len", TermKind::kLinear, "drum_length_m", 0.18, "", 0.0});
  f.terms.push_back({"k_level", TermKind::kOffset, "", 0.0, "", 0.0});
  ASSERT_EQ(validate(f), "");
  EXPECT_TRUE(extra_variables(f) == std::vector<std::string>{"drum_length_m"});
  std::vector<double> p = {19.07, 0.82, 0.11, 0.35, 0.02, 1.37, 2.0, -2.5};
  const Observation o = sample();
  const double base = evaluate(base_form(), std::span<const double>(p.data(), 6), o);
  std::vector<double> g(p.size());
  EXPECT_NEAR(evaluate(f, p, o, g), base * (1 + 2.0 * (0.25 - 0.18)) - 2.5, 1e-12);
  EXPECT_EQ(g[7], 1.0);
  EXPECT_NEAR(g[0], base / 19.07 * (1 + 2.0 * (0.25 - 0.18)), 1e-12);  // a is not shifted
  EXPECT_NE(describe(f).find(" + k_level"), std::string::npos) << describe(f);
  const Form back = form_from_json(nlohmann::json::parse(form_to_json(f).dump()));
  EXPECT_DOUBLE_EQ(evaluate(back, p, o), evaluate(f, p, o));
  // An offset reads no variable, and it makes the AoR ratio between speeds depend on friction.
  EXPECT_FALSE(speed_separable(f));
  f.terms.back().x = "froude";
  EXPECT_NE(validate(f), "");
}

TEST(Form, SeparabilityFollowsTheTerms) {
  EXPECT_TRUE(speed_separable(base_form()));
  Form f = base_form();
  f.terms.push_back({"k", TermKind::kSquare, "froude", 0.0, "", 0.0});
  EXPECT_TRUE(speed_separable(f));
  f.terms.push_back({"k2", TermKind::kProduct, "froude", 0.0, "mu_s", 0.0});
  EXPECT_FALSE(speed_separable(f));
}

TEST(FormJson, RoundTripKeepsEveryTerm) {
  const Form f = extended_form();
  const Form g = form_from_json(nlohmann::json::parse(form_to_json(f).dump()));
  EXPECT_EQ(g.name, f.name);
  EXPECT_EQ(g.version, f.version);
  ASSERT_EQ(g.terms.size(), f.terms.size());
  std::vector<double> p = {19.07, 0.82, 0.11, 0.35, 0.02, 1.37, 0.3, -0.5, 0.2, 0.1};
  EXPECT_DOUBLE_EQ(evaluate(f, p, sample()), evaluate(g, p, sample()));
  EXPECT_EQ(describe(f), describe(g));
}

TEST(FormJson, RejectsUnknownKind) {
  nlohmann::json j = form_to_json(extended_form());
  j["terms"][0]["kind"] = "cubic";
  EXPECT_THROW(form_from_json(j), std::invalid_argument);
}

}  // namespace
}  // namespace repose::model
