// Regression tests for issue 12: each request that once killed the daemon or left bad data
// behind, answered here through the same router the server uses (no sockets), with what it must
// answer now and what must (not) have been stored.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <random>
#include <string>

#include "api/diagnosis_routes.hpp"
#include "api/error.hpp"
#include "api/job_routes.hpp"
#include "api/model_routes.hpp"
#include "api/query.hpp"
#include "api/result_routes.hpp"
#include "api/sweep_routes.hpp"
#include "storage/errors.hpp"
#include "tests/api/error_body.hpp"
#include "tests/api/service_fixture.hpp"
#include "text/utf8.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

TEST(Utf8, AcceptsWellFormedAndRejectsEveryIllFormedKind) {
  EXPECT_TRUE(text::is_valid_utf8(""));
  EXPECT_TRUE(text::is_valid_utf8("plain ascii"));
  EXPECT_TRUE(text::is_valid_utf8("\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80 \xF4\x8F\xBF\xBF"));
  EXPECT_EQ(text::invalid_utf8_offset("ab\xFF"), 2u);            // never a UTF-8 byte
  EXPECT_EQ(text::invalid_utf8_offset("\xC0\xAE"), 0u);          // overlong '.'
  EXPECT_EQ(text::invalid_utf8_offset("\xE0\x80\xAF"), 0u);      // overlong, 3 bytes
  EXPECT_EQ(text::invalid_utf8_offset("x\xED\xA0\x80"), 1u);     // UTF-16 surrogate
  EXPECT_EQ(text::invalid_utf8_offset("\xF4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(text::invalid_utf8_offset("\xE2\x82"), 0u);          // cut short
  EXPECT_EQ(text::invalid_utf8_offset("\xC3"), 0u);              // cut short
  EXPECT_EQ(text::invalid_utf8_offset("\x80"), 0u);              // lone continuation
  EXPECT_EQ(text::invalid_utf8_offset("\xC3\xA9\xC3\x28"), 2u);  // bad continuation
}

TEST(ParseTarget, RefusesTargetsThatDecodeToInvalidUtf8) {
  for (const char* target :
       {"/%FF", "/v1/jobs/%FF", "/v1/sweeps/%FF", "/%c0%ae%c0%ae/etc/passwd",
        "/v1/predict?mu_s=0.5&mu_r=0.1&rpm=20&%C3=1", "/v1/diagnosis?dataset=%FF",
        "/v1/results/import?preset=quick&source=%FF", "/v1/measurements?name=%FF"}) {
    Request r;
    EXPECT_FALSE(parse_target(target, &r)) << target;
  }
  Request ok;
  EXPECT_TRUE(parse_target("/v1/measurements?name=caf%C3%A9", &ok));
  EXPECT_EQ(ok.query.at("name"), "caf\xC3\xA9");
}

TEST(ErrorResponse, NeverThrowsOnBytesThatAreNotUtf8) {
  const Response r = error_response(404, "not_found", "no route /\xFF\xFE", "\xC3");
  EXPECT_EQ(r.status, 404);
  EXPECT_NE(error_of(r).at("message").get<std::string>().find("no route /"), std::string::npos);
}

TEST(ParseJson, OneDepthLimitForEveryBody) {
  std::string deep = "{\"x\":";
  for (int i = 0; i < 200000; ++i) deep += '[';
  for (int i = 0; i < 200000; ++i) deep += ']';
  deep += '}';
  try {
    parse_json_object(deep);
    FAIL() << "a 200,000-deep body was parsed";
  } catch (const ApiError& e) {
    EXPECT_EQ(e.status(), 400);
    EXPECT_EQ(e.code(), "bad_json");
  }
  std::string at_limit =
      "{\"x\":" + std::string(kMaxJsonDepth - 1, '[') + std::string(kMaxJsonDepth - 1, ']') + "}";
  EXPECT_NO_THROW(parse_json_object(at_limit));
  EXPECT_THROW(parse_json_object("{\"x\":" + std::string(kMaxJsonDepth, '[') +
                                 std::string(kMaxJsonDepth, ']') + "}"),
               ApiError);
  // A NUL ends the text for the parser: what follows it must not be silently ignored.
  EXPECT_THROW(parse_json_object(std::string("{\"a\":1}\0{\"x\":1}", 15)), ApiError);
  // Brackets inside strings are text, not nesting.
  EXPECT_NO_THROW(parse_json_object("{\"x\":\"" + std::string(1000, '[') + "\\\"[\"}"));
}

Router failing_router(std::vector<std::string>* log) {
  Router router;
  router.set_error_log([log](const std::string& line) { log->push_back(line); });
  router.add({"GET",
              "/full",
              [](const Request&) -> Response {
                throw storage::Full("exec 'COMMIT': database or disk is full");
              },
              {"", {}, "", {200}}});
  router.add({"GET",
              "/sql",
              [](const Request&) -> Response {
                throw storage::StorageError("prepare 'SELECT secret FROM t': no such table: t");
              },
              {"", {}, "", {200}}});
  router.add({"GET",
              "/busy",
              [](const Request&) -> Response {
                throw storage::Busy("step 'INSERT INTO jobs': database is locked");
              },
              {"", {}, "", {200}}});
  router.add({"GET", "/odd", [](const Request&) -> Response { throw 42; }, {"", {}, "", {200}}});
  return router;
}

TEST(Router, InternalFailuresReachTheLogNotTheClient) {
  std::vector<std::string> log;
  const Router router = failing_router(&log);
  Request full;
  full.method = "GET";
  full.path = "/full";
  const Response a = router.dispatch(full);
  EXPECT_EQ(a.status, 507);
  EXPECT_EQ(error_of(a).at("code"), "storage_full");
  EXPECT_EQ(a.body.find("COMMIT"), std::string::npos) << a.body;

  Request sql = full;
  sql.path = "/sql";
  const Response b = router.dispatch(sql);
  EXPECT_EQ(b.status, 500);
  EXPECT_EQ(b.body.find("SELECT"), std::string::npos) << b.body;
  EXPECT_EQ(b.body.find("secret"), std::string::npos) << b.body;
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log.back().find("no such table"), std::string::npos);

  Request busy = full;
  busy.path = "/busy";
  const std::size_t logged = log.size();
  const Response c = router.dispatch(busy);
  EXPECT_EQ(c.status, 503);
  EXPECT_EQ(error_of(c).at("code"), "busy");
  EXPECT_EQ(c.body.find("INSERT"), std::string::npos) << c.body;
  EXPECT_EQ(log.size(), logged);  // retryable: no operator needs to see it

  Request odd = full;
  odd.path = "/odd";
  EXPECT_EQ(router.dispatch(odd).status, 500);
}

class HostileRoutes : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_job_routes(router_, *context_);
    add_sweep_routes(router_, *context_);
    add_result_routes(router_, *context_);
    add_model_routes(router_, *context_);
    add_diagnosis_routes(router_, *context_);
  }
  std::int64_t job_count() {
    return json::parse(call("GET", "/v1/jobs").body).at("total").get<std::int64_t>();
  }
  std::int64_t result_count() {
    const Response r = call("GET", "/v1/results");
    EXPECT_EQ(r.status, 200) << r.body;
    return json::parse(r.body).at("total").get<std::int64_t>();
  }
};

TEST_F(HostileRoutes, DeeplyNestedSweepBaseIsRefusedNotRecursed) {
  std::string body = R"({"preset":"tiny","base":{"x":)";
  body += std::string(200000, '[') + std::string(200000, ']');
  body += R"(},"grid":{"mu_s":[0.5],"mu_r":[0.1],"rpm":[10]}})";
  const Response r = call("POST", "/v1/sweeps", body);
  EXPECT_EQ(r.status, 400) << r.body;
  EXPECT_EQ(error_of(r).at("code"), "bad_json");
  EXPECT_EQ(job_count(), 0);
}

TEST_F(HostileRoutes, SweepNumbersMustBeWhatTheyClaim) {
  // 1e-400 parses as 0: an rpm of 0 must be refused, not queued.
  Response zero = call("POST", "/v1/sweeps",
                       R"({"preset":"tiny","grid":{"mu_s":[0.5],"mu_r":[0.1],"rpm":[1e-400]}})");
  EXPECT_EQ(zero.status, 422) << zero.body;
  EXPECT_NE(error_of(zero).at("field").get<std::string>().find("rpm"), std::string::npos);
  Response n = call("POST", "/v1/sweeps", R"({"preset":"tiny","design":"sobol","n":1.5})");
  EXPECT_EQ(n.status, 400) << n.body;
  EXPECT_EQ(error_of(n).at("field"), "n");
  Response seed =
      call("POST", "/v1/sweeps", R"({"preset":"tiny","design":"sobol","n":2,"seed":1.5})");
  EXPECT_EQ(seed.status, 400) << seed.body;
  EXPECT_EQ(error_of(seed).at("field"), "seed");
  EXPECT_EQ(job_count(), 0);
  Response ok = call("POST", "/v1/sweeps", R"({"preset":"tiny","design":"sobol","n":2,"seed":3})");
  EXPECT_EQ(ok.status, 202) << ok.body;
  EXPECT_EQ(job_count(), 2);
}

TEST_F(HostileRoutes, RpmZeroJobIsRefused) {
  const Response r = call("POST", "/v1/jobs", R"({"preset":"tiny","rpm":0})");
  EXPECT_EQ(r.status, 422) << r.body;
  EXPECT_EQ(error_of(r).at("field"), "rpm");
}

TEST_F(HostileRoutes, AJobThatWouldRunForDaysIsRefusedWithItsCost) {
  const Response r =
      call("POST", "/v1/jobs",
           R"({"preset":"paper","duration_s":600,"mode":"fixed","sample_interval_s":0.01})");
  EXPECT_EQ(r.status, 422) << r.body;
  EXPECT_EQ(error_of(r).at("code"), "too_costly");
  EXPECT_NE(error_of(r).at("message").get<std::string>().find("particle-steps"), std::string::npos);
  EXPECT_EQ(job_count(), 0);
  // The paper's own run (30 s) stays within the default limit.
  EXPECT_EQ(call("POST", "/v1/jobs", R"({"preset":"paper"})").status, 202);
}

TEST_F(HostileRoutes, ImportWithABadSourceOrBodyStoresNothingAndListingKeepsWorking) {
  const std::string csv = "rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n10,0.5,0.2,30.5,0.4\n";
  EXPECT_EQ(call("POST", "/v1/results/import?preset=quick&source=a%20b", csv).status, 422);
  EXPECT_EQ(call("POST", "/v1/results/import?preset=quick&source=a/b", csv).status, 422);
  const Response bytes =
      call("POST", "/v1/results/import?preset=quick", "\xFFrpm,mu_s,mu_r,aor_deg\n10,0.5,0.2,30\n");
  EXPECT_EQ(bytes.status, 400) << bytes.body;
  EXPECT_EQ(error_of(bytes).at("code"), "bad_csv");
  EXPECT_EQ(result_count(), 0);
  EXPECT_EQ(call("POST", "/v1/results/import?preset=quick&source=plant-2.a_b", csv).status, 200);
  EXPECT_EQ(result_count(), 1);
}

TEST_F(HostileRoutes, PoisonedImportRowsAreRefused) {
  for (const char* row : {"1e-300,0.5,0.2,30,0.4", "10,0.5,0.2,30,1e-300", "0,0.5,0.2,30,0.4",
                          "10,0.5,0.2,30,0.004"}) {
    const std::string csv = std::string("rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n") + row + "\n";
    const Response r = call("POST", "/v1/results/import?preset=quick", csv);
    EXPECT_EQ(r.status, 400) << row << ": " << r.body;
  }
  EXPECT_EQ(result_count(), 0);
}

TEST_F(HostileRoutes, MeasurementNamesAreCheckedBeforeAnythingIsStored) {
  Request r;
  r.method = "POST";
  ASSERT_TRUE(parse_target("/v1/measurements?name=two%20words", &r));
  r.content_type = "text/csv";
  r.body = "rpm,aor_deg\n10,30\n20,32\n";
  const Response bad = router_.dispatch(r);
  EXPECT_EQ(bad.status, 422) << bad.body;
  EXPECT_EQ(error_of(bad).at("field"), "name");
  const Response list = call("GET", "/v1/measurements");
  EXPECT_EQ(list.status, 200) << list.body;
  EXPECT_TRUE(json::parse(list.body).at("datasets").empty());
}

TEST_F(HostileRoutes, PredictionsAreAnglesOfReposeOrRefused) {
  const Response far = call("GET", "/v1/predict?mu_s=0&mu_r=0&rpm=200&drum_diameter_m=10");
  EXPECT_EQ(far.status, 422) << far.body;
  EXPECT_EQ(error_of(far).at("code"), "not_physical");
  // Every in-range query: a 422, or an AoR in (0, 90) with intervals inside [0, 90].
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> mu(0.0, 2.0), rpm(0.1, 200.0), logd(-2.0, 1.0);
  int answered = 0;
  for (int i = 0; i < 900; ++i) {
    char target[200];
    std::snprintf(target, sizeof target,
                  "/v1/predict?mu_s=%.6g&mu_r=%.6g&rpm=%.6g&drum_diameter_m=%.6g", mu(rng), mu(rng),
                  rpm(rng), std::pow(10.0, logd(rng)));
    const Response r = call("GET", target);
    if (r.status == 422) {
      EXPECT_EQ(error_of(r).at("code"), "not_physical") << target;
      continue;
    }
    ASSERT_EQ(r.status, 200) << target << " " << r.body;
    const json p = json::parse(r.body);
    const double aor = p.at("aor_deg").get<double>();
    EXPECT_GT(aor, 0.0) << target;
    EXPECT_LT(aor, 90.0) << target;
    for (const char* k : {"ci95_deg", "pi95_deg"}) {
      EXPECT_GE(p.at(k)[0].get<double>(), 0.0) << target;
      EXPECT_LE(p.at(k)[1].get<double>(), 90.0) << target;
    }
    ++answered;
  }
  EXPECT_GT(answered, 100);  // most of the box below the critical speed is answered
  // A batch answers the point it cannot predict with that point's error, the others as usual.
  const Response batch = call("POST", "/v1/predict",
                              R"({"points":[{"mu_s":0.8,"mu_r":0.35,"rpm":20},)"
                              R"({"mu_s":0,"mu_r":0,"rpm":200,"drum_diameter_m":10}]})");
  ASSERT_EQ(batch.status, 200) << batch.body;
  const json answer = json::parse(batch.body);
  EXPECT_GT(answer.at("predictions")[0].at("aor_deg").get<double>(), 0.0);
  EXPECT_EQ(answer.at("predictions")[1].at("error").at("code"), "not_physical");
  EXPECT_EQ(answer.at("predictions")[1].at("error").at("field"), "points[1].rpm");
  EXPECT_EQ(answer.at("n_failed"), 1);
}

}  // namespace
}  // namespace repose::api
