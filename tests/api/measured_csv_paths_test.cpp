// One reader of measured AoR (model/measurements_csv.hpp): the same file is accepted or refused
// alike by `repose calibrate` and `repose diagnose` (which call the reader) and by the HTTP
// upload (POST /v1/measurements) and import (POST /v1/results/import), each refusal naming the
// field at fault. The verdicts are stated per file from the documented ranges, not read back.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "api/measurement_routes.hpp"
#include "api/result_routes.hpp"
#include "model/measurements_csv.hpp"
#include "tests/api/service_fixture.hpp"
#include "text/csv_table.hpp"

namespace repose::api {
namespace {

// Fr = w sqrt(D / 2g) of `rpm` in the paper's 0.14 m drum (paper eq. 1).
std::string froude_text(double rpm, double factor = 1.0) {
  return std::to_string(factor * rpm * 2.0 * std::numbers::pi / 60.0 *
                        std::sqrt(0.14 / (2.0 * 9.81)));
}

struct Case {
  const char* what;
  std::string csv;
  bool accepted;
  const char* field;  // the column a refusal names ("" when accepted)
};

std::vector<Case> cases() {
  const std::string head = "rpm,froude,mu_s,mu_r,aor_deg,aor_sd_deg\n";
  return {
      {"rpm and froude agree", head + "20," + froude_text(20) + ",0.5,0.2,35,0.4\n", true, ""},
      {"within 0.1 %", head + "20," + froude_text(20, 1.0008) + ",0.5,0.2,35,0.4\n", true, ""},
      {"0.3 % apart", head + "20," + froude_text(20, 1.003) + ",0.5,0.2,35,0.4\n", false, "rpm"},
      {"rpm below 0.1 beside a froude", head + "0.05," + froude_text(0.05) + ",0.5,0.2,35,0.4\n",
       false, "rpm"},
      {"rpm above 200 alone", "rpm,mu_s,mu_r,aor_deg\n250,0.5,0.2,35\n", false, "rpm"},
      {"froude at 1", "froude,mu_s,mu_r,aor_deg\n1.0,0.5,0.2,35\n", false, "froude"},
      {"sd below 0.01", "rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n20,0.5,0.2,35,0.001\n", false,
       "aor_sd_deg"},
      {"aor at 90", "rpm,mu_s,mu_r,aor_deg\n20,0.5,0.2,90\n", false, "aor_deg"},
      {"mu_s above 10", "rpm,mu_s,mu_r,aor_deg\n20,11,0.2,35\n", false, "mu_s"},
      {"a 10.5 m drum", "rpm,mu_s,mu_r,aor_deg,drum_diameter_m\n2,0.5,0.2,35,10.5\n", false,
       "drum_diameter_m"},
      {"a text cell in mu_r", "rpm,mu_s,mu_r,aor_deg\n20,0.5,low,35\n", false, "mu_r"},
      {"covariates and labels", "rpm,mu_s,mu_r,aor_deg,humidity,operator\n20,0.5,0.2,35,40,ann\n",
       true, ""},
  };
}

// The CLI paths: the reader itself, as calibrate (ResultsKind::kMeasurements) and diagnose
// (frictions assumable) call it. Returns the field a refusal names, or "" when accepted.
std::string refused_field_calibrate(const std::string& csv) {
  try {
    model::parse_results_csv(csv, model::ResultsKind::kMeasurements);
    return "";
  } catch (const text::CsvError& e) {
    return e.column_name();
  } catch (const model::MeasurementError& e) {
    return e.column();
  }
}
std::string refused_field_diagnose(const std::string& csv) {
  try {
    model::parse_measurements_csv(csv, {.mu_s = 0.8, .mu_r = 0.35});
    return "";
  } catch (const text::CsvError& e) {
    return e.column_name();
  } catch (const model::MeasurementError& e) {
    return e.column();
  }
}

class MeasuredCsvPaths : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_measurement_routes(router_, *context_);
    add_result_routes(router_, *context_);
  }
  Response post_csv(const std::string& target, const std::string& body) {
    Request r;
    r.method = "POST";
    EXPECT_TRUE(parse_target(target, &r));
    r.content_type = "text/csv";
    r.body = body;
    return router_.dispatch(r);
  }
};

TEST_F(MeasuredCsvPaths, TheSameFileIsAcceptedOrRefusedAlikeByTheCliAndHttp) {
  int n = 0;
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.what);
    const std::string name = "d" + std::to_string(n++);
    EXPECT_EQ(refused_field_calibrate(c.csv), c.field) << c.csv;
    EXPECT_EQ(refused_field_diagnose(c.csv), c.field) << c.csv;
    const Response upload = post_csv("/v1/measurements?name=" + name, c.csv);
    const Response import = post_csv("/v1/results/import?preset=tiny&source=" + name, c.csv);
    if (c.accepted) {
      EXPECT_EQ(upload.status, 201) << upload.body;
      EXPECT_EQ(import.status, 200) << import.body;
      continue;
    }
    EXPECT_EQ(upload.status, 400) << upload.body;
    EXPECT_EQ(import.status, 400) << import.body;
    const auto import_error = nlohmann::json::parse(import.body)["error"];
    EXPECT_EQ(import_error["field"], c.field) << import.body;
    // Both name the field in their message (the upload's bad_measurements has no field member).
    EXPECT_NE(upload.body.find(c.field), std::string::npos) << upload.body;
    EXPECT_NE(import_error["message"].get<std::string>().find(c.field), std::string::npos);
  }
}

}  // namespace
}  // namespace repose::api
