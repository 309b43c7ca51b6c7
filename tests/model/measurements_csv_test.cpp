// The one reader of AoR tables in CSV (model/measurements_csv.hpp) and the CSV table under it
// (text/csv_table.hpp): the formats it reads, the one set of rules it checks them by, and errors
// that name the line and the column.
#include "model/measurements_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "text/csv_table.hpp"

namespace repose::model {
namespace {

using text::ColumnType;
using text::CsvError;
using text::CsvTable;

// Expects a CsvError (the text cannot be read as a table) at the given line and column whose
// message contains `what`.
void expect_csv_error(const std::string& csv, std::size_t line, std::size_t column,
                      const std::string& what, ResultsKind kind = ResultsKind::kResults) {
  try {
    parse_results_csv(csv, kind);
    FAIL() << "no error for:\n" << csv;
  } catch (const CsvError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    if (line > 0) {
      EXPECT_NE(std::string(e.what()).find("line " + std::to_string(line)), std::string::npos);
    }
  }
}

// Expects a MeasurementError (the table breaks a rule) naming `column` (and `line`, when not 0)
// whose message contains `what`.
void expect_rule_error(const std::string& csv, std::size_t line, const std::string& column,
                       const std::string& what, ResultsKind kind = ResultsKind::kResults) {
  try {
    parse_results_csv(csv, kind);
    FAIL() << "no error for:\n" << csv;
  } catch (const MeasurementError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    if (!column.empty()) {
      EXPECT_NE(std::string(e.what()).find("'" + column + "'"), std::string::npos) << e.what();
    }
    if (line > 1) {
      EXPECT_NE(std::string(e.what()).find("line " + std::to_string(line)), std::string::npos);
    }
  }
}

// Fr = w sqrt(D / 2g) of `rpm` in the paper's 0.14 m drum, written out (paper eq. 1).
double froude_at(double rpm) {
  return rpm * 2.0 * std::numbers::pi / 60.0 * std::sqrt(0.14 / (2.0 * 9.81));
}

TEST(MeasurementsCsv, ReadsTheFitFormatWithCovariatesAndLabels) {
  const auto r = parse_results_csv(
      "rpm,mu_s,mu_r,aor_deg,aor_sd_deg,drum_length_m,source\r\n"
      "20,0.8,0.35,40.28,0.67,0.18,experiment\r\n"
      "\r\n"
      "5,0.5,\"0.2\",30.0,0.5,0.18,\"sim, run 2\"\r\n");
  ASSERT_EQ(r.observations.size(), 2u);
  EXPECT_TRUE(r.has_sd);
  EXPECT_NEAR(r.observations[0].froude, 0.1769, 5e-5);
  EXPECT_EQ(r.observations[1].mu_r, 0.2);
  EXPECT_EQ(r.observations[0].covariates.at("drum_length_m"), 0.18);
  EXPECT_EQ(r.covariates, std::vector<std::string>{"drum_length_m"});
  EXPECT_EQ(r.lines[1], 4u);
  EXPECT_EQ(r.observations[0].drum_diameter_m, 0.14);
  EXPECT_EQ(r.identities[1].rpm, 5.0);  // as written
}

TEST(MeasurementsCsv, FroudeInsteadOfRpmAndNoSd) {
  const auto r = parse_results_csv("froude,mu_s,mu_r,aor_deg\n0.1,0.5,0.5,35\n");
  EXPECT_FALSE(r.has_sd);
  EXPECT_EQ(r.observations[0].froude, 0.1);
  EXPECT_EQ(r.observations[0].sd_deg, 1.0);
  EXPECT_FALSE(r.identities[0].rpm);
}

TEST(MeasurementsCsv, MeasurementsNeedNoFriction) {
  const auto r =
      parse_results_csv("rpm,aor_deg,aor_sd_deg\n5,37.25,0.33\n", ResultsKind::kMeasurements);
  EXPECT_EQ(r.observations.size(), 1u);
  expect_rule_error("rpm,aor_deg,aor_sd_deg\n5,37.25,0.33\n", 1, "mu_s", "missing column 'mu_s'");
}

TEST(MeasurementsCsv, AnExportReadsAsMeasurementsWithItsIdentityAsLabels) {
  // docs/data/study-quick.csv's shape: a spec hash of digits only beside hex ones, and seeds.
  const std::string csv =
      "source,preset,rpm,mu_s,mu_r,aor_deg,aor_sd_deg,drum_diameter_m,seed,warm_start,spec_hash,"
      "engine_version\n"
      "engine,quick,20,0.8,0.35,39.1,0.1,0.14,1,false,0f6d5d491cc084a4,0.1.0\n"
      "engine,quick,5,0.5,0.2,30.2,0.1,0.14,2,false,1234567890123456,0.1.0\n"
      "engine,quick,30,0.2,0.7,28.0,0.1,0.14,1,false,9e10,0.1.0\n";
  const MeasurementSet m = parse_measurements_csv(csv);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_TRUE(m.covariates.empty());  // a fill seed is no covariate
  ASSERT_TRUE(m.labels.count("spec_hash"));
  EXPECT_EQ(m.labels.at("spec_hash")[2], "9e10");
  EXPECT_EQ(m.labels.at("seed")[1], "2");
  const ResultsCsv r = parse_results_csv(csv);
  EXPECT_EQ(r.identities[2].spec_hash, "9e10");
  EXPECT_EQ(r.identities[1].seed, "2");
  EXPECT_EQ(r.identities[0].warm_start, "false");
  EXPECT_EQ(r.identities[0].engine_version, "0.1.0");
}

TEST(MeasurementsCsv, BadTablesNameLineAndColumn) {
  expect_csv_error("rpm,mu_s,mu_r,aor_deg\n5,0.5,0.5,30\n10,abc,0.5,31\n", 3, 2, "not a number");
  expect_csv_error("rpm,mu_s,mu_r,aor_deg\n5,0.5,nan,30\n", 2, 3, "not a finite number");
  expect_csv_error("rpm,mu_s,mu_r,aor_deg\n5,0.5,0.5,inf\n", 2, 4, "not a finite number");
  expect_csv_error("rpm,mu_s,mu_r,aor_deg\n5,0.5,0.5,30\n5,0.5,0.5\n", 3, 0, "3 cells");
  expect_csv_error("rpm,mu_s,mu_r,aor_deg\n5,,0.5,30\n", 2, 2, "empty cell");
  expect_csv_error("rpm,mu_s,mu_r,aor_deg,humidity\n5,0.5,0.5,30,0.4\n5,0.5,0.5,30,wet\n", 3, 5,
                   "unknown column type");
  expect_csv_error("rpm,mu_s,mu_r,aor_deg\n", 1, 0, "no data rows");
  expect_csv_error("", 0, 0, "no header");
  expect_csv_error("rpm,mu_s,mu_s,aor_deg\n", 1, 3, "duplicate");
  expect_csv_error("rpm,mu_s,mu_r,aor_deg\n5,0.5,0.5,\"30\n", 2, 4, "unterminated quote");
}

TEST(MeasurementsCsv, BrokenRulesNameLineColumnAndRange) {
  expect_rule_error("rpm,mu_s,aor_deg\n5,0.5,30\n", 1, "mu_r", "missing column 'mu_r'");
  expect_rule_error("mu_s,mu_r,aor_deg\n0.5,0.5,30\n", 0, "", "'rpm' (or 'froude')");
  expect_rule_error("rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n5,0.5,0.5,30,-0.2\n", 2, "aor_sd_deg",
                    "outside the allowed range [0.01, 45]");
  expect_rule_error("rpm,mu_s,mu_r,aor_deg\n-5,0.5,0.5,30\n", 2, "rpm",
                    "outside the allowed range [0.1, 200]");
  expect_rule_error("rpm,froude,mu_s,mu_r,aor_deg\n20,0.3,0.5,0.5,30\n", 2, "rpm", "disagrees");
}

// One set of rules: rpm keeps its range when froude is also given, and the two agree within
// 0.1 % (the HTTP upload's rule; the results reader had allowed 0.5 % and no rpm range).
TEST(MeasurementsCsv, RpmBesideFroudeKeepsItsRangeAndAgreesWithinATenthOfAPercent) {
  const auto row = [](double rpm, double froude) {
    return "rpm,froude,mu_s,mu_r,aor_deg\n" + std::to_string(rpm) + "," + std::to_string(froude) +
           ",0.5,0.2,30\n";
  };
  EXPECT_NO_THROW(parse_results_csv(row(20, froude_at(20) * 1.0005)));
  expect_rule_error(row(20, froude_at(20) * 1.003), 2, "rpm", "disagrees");
  expect_rule_error(row(0.05, froude_at(0.05)), 2, "rpm", "outside the allowed range [0.1, 200]");
  expect_rule_error(row(0.05, froude_at(0.05)), 2, "rpm", "[0.1, 200]", ResultsKind::kMeasurements);
}

TEST(MeasurementsCsv, TheFormatNamesEveryColumnWithItsRange) {
  const std::string f = measurements_csv_format();
  for (const char* part :
       {"aor_deg (0, 90)", "rpm [0.1, 200]", "froude [0.0001, 1)", "within 0.1 %", "mu_s [0, 10]",
        "mu_r [0, 10]", "aor_sd_deg [0.01, 45]", "drum_diameter_m [0.01, 10] (default 0.14)"})
    EXPECT_NE(f.find(part), std::string::npos) << part << " not in: " << f;
}

TEST(CsvTable, TypesColumnsAndGuardsAccess) {
  const auto t = CsvTable::parse("x,name\n1.5,a\n+2,b\n");
  EXPECT_EQ(t.type(0), ColumnType::kNumber);
  EXPECT_EQ(t.type(1), ColumnType::kLabel);
  EXPECT_EQ(t.number(1, 0), 2.0);
  EXPECT_EQ(t.label(0, 1), "a");
  EXPECT_THROW(t.number(0, 1), CsvError);
  EXPECT_EQ(t.index("name"), 1);
  EXPECT_EQ(t.index("nope"), -1);
}

}  // namespace
}  // namespace repose::model
