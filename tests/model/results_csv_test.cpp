#include "api/results_csv.hpp"

#include <gtest/gtest.h>

#include "api/measurements_csv.hpp"

namespace repose::api {
namespace {

// Expects a CsvError at the given line and column whose message contains `text`.
void expect_error(const std::string& csv, std::size_t line, std::size_t column,
                  const std::string& text, ResultsKind kind = ResultsKind::kResults) {
  try {
    parse_results_csv(csv, kind);
    FAIL() << "no error for:\n" << csv;
  } catch (const CsvError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    if (line > 0) {
      EXPECT_NE(std::string(e.what()).find("line " + std::to_string(line)), std::string::npos);
    }
  }
}

TEST(ResultsCsv, ReadsTheFitFormatWithCovariatesAndLabels) {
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
}

TEST(ResultsCsv, FroudeInsteadOfRpmAndNoSd) {
  const auto r = parse_results_csv("froude,mu_s,mu_r,aor_deg\n0.1,0.5,0.5,35\n");
  EXPECT_FALSE(r.has_sd);
  EXPECT_EQ(r.observations[0].froude, 0.1);
  EXPECT_EQ(r.observations[0].sd_deg, 1.0);
}

TEST(ResultsCsv, MeasurementsNeedNoFriction) {
  const auto r =
      parse_results_csv("rpm,aor_deg,aor_sd_deg\n5,37.25,0.33\n", ResultsKind::kMeasurements);
  EXPECT_EQ(r.observations.size(), 1u);
  expect_error("rpm,aor_deg,aor_sd_deg\n5,37.25,0.33\n", 1, 0, "missing column 'mu_s'");
}

TEST(ResultsCsv, AnExportReadsAsMeasurementsWithItsIdentityAsLabels) {
  // docs/data/study-quick.csv's shape: a spec hash of digits only beside hex ones, and seeds.
  const std::string csv =
      "source,preset,rpm,mu_s,mu_r,aor_deg,aor_sd_deg,drum_diameter_m,seed,warm_start,spec_hash,"
      "engine_version\n"
      "engine,quick,20,0.8,0.35,39.1,0.1,0.14,1,false,0f6d5d491cc084a4,0.1.0\n"
      "engine,quick,5,0.5,0.2,30.2,0.1,0.14,2,false,1234567890123456,0.1.0\n"
      "engine,quick,30,0.2,0.7,28.0,0.1,0.14,1,false,9e10,0.1.0\n";
  const model::MeasurementSet m = parse_measurements_csv(csv);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_TRUE(m.covariates.empty());  // a fill seed is no covariate
  ASSERT_TRUE(m.labels.count("spec_hash"));
  EXPECT_EQ(m.labels.at("spec_hash")[2], "9e10");
  EXPECT_EQ(m.labels.at("seed")[1], "2");
}

TEST(ResultsCsv, BadInputsNameLineAndColumn) {
  expect_error("rpm,mu_s,aor_deg\n5,0.5,30\n", 1, 0, "missing column 'mu_r'");
  expect_error("mu_s,mu_r,aor_deg\n0.5,0.5,30\n", 1, 0, "'rpm'");
  expect_error("rpm,mu_s,mu_r,aor_deg\n5,0.5,0.5,30\n10,abc,0.5,31\n", 3, 2, "not a number");
  expect_error("rpm,mu_s,mu_r,aor_deg\n5,0.5,nan,30\n", 2, 3, "not a finite number");
  expect_error("rpm,mu_s,mu_r,aor_deg\n5,0.5,0.5,inf\n", 2, 4, "not a finite number");
  expect_error("rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n5,0.5,0.5,30,-0.2\n", 2, 5, "allowed range");
  expect_error("rpm,mu_s,mu_r,aor_deg\n5,0.5,0.5,30\n5,0.5,0.5\n", 3, 0, "3 cells");
  expect_error("rpm,mu_s,mu_r,aor_deg\n5,,0.5,30\n", 2, 2, "empty cell");
  expect_error("rpm,mu_s,mu_r,aor_deg,humidity\n5,0.5,0.5,30,0.4\n5,0.5,0.5,30,wet\n", 3, 5,
               "unknown column type");
  expect_error("rpm,mu_s,mu_r,aor_deg\n", 1, 0, "no data rows");
  expect_error("", 0, 0, "no header");
  expect_error("rpm,mu_s,mu_s,aor_deg\n", 1, 3, "duplicate");
  expect_error("rpm,mu_s,mu_r,aor_deg\n5,0.5,0.5,\"30\n", 2, 4, "unterminated quote");
  expect_error("rpm,froude,mu_s,mu_r,aor_deg\n20,0.3,0.5,0.5,30\n", 2, 2, "disagrees");
  expect_error("rpm,mu_s,mu_r,aor_deg\n-5,0.5,0.5,30\n", 2, 1, "allowed range");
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
}  // namespace repose::api
