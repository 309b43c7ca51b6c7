// Issue 35 at POST /v1/predict: the batch's common shape is read by api/batch_points.hpp's
// scanner instead of a JSON tree, and its answer must be byte for byte the one the general
// (nlohmann::json) path gives; the NDJSON batch (100 000 points, 8 MiB) answers line i as the
// JSON batch's predictions[i]; the route's body limit depends on the body's media type.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "api/batch_points.hpp"
#include "api/model_routes.hpp"
#include "api/predict_batch.hpp"
#include "tests/api/error_body.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

// The text of each element of the answer's "predictions" array, as written.
std::vector<std::string> written_predictions(const std::string& body) {
  std::vector<std::string> out;
  std::size_t at = body.find("\"predictions\":[");
  if (at == std::string::npos) return out;
  at += 15;
  int depth = 0;
  bool in_string = false;
  std::size_t start = at;
  for (std::size_t i = at; i < body.size(); ++i) {
    const char c = body[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      ++depth;
    } else if ((c == ',' || c == ']') && depth == 0) {
      if (i > start) out.push_back(body.substr(start, i - start));
      if (c == ']') break;
      start = i + 1;
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return out;
}

class PredictFastPath : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_model_routes(router_, *context_);
  }
  Response post(const std::string& body, const std::string& type = "application/json",
                const std::string& query = "") {
    Request r;
    r.method = "POST";
    EXPECT_TRUE(parse_target("/v1/predict" + query, &r));
    r.body = body;
    r.content_type = type;
    return router_.dispatch(r);
  }
};

// Points the scanner reads, with every kind of answer: integers, -0, exponents, long mantissas,
// whitespace, nulls, a missing value, out of range, Fr >= 1, the drum given.
const char* const kPoints =
    R"([{"mu_s":0.8,"mu_r":0.35,"rpm":20}, { "rpm" : 3.3e0 , "mu_r":9E-1,"mu_s":0.05 },)"
    R"({"mu_s":1,"mu_r":-0,"rpm":55,"drum_diameter_m":0.31},)"
    R"({"mu_s":0.12345678901234567890123,"mu_r":0.1,"rpm":12.000000000000001},)"
    R"({"mu_s":0,"mu_r":0,"rpm":200,"drum_diameter_m":10},{"mu_s":11,"mu_r":0.35,"rpm":20},)"
    R"({"mu_s":0.8,"mu_r":0.35},{"mu_s":0.8,"mu_r":null,"rpm":20},{},)"
    "\n\t{\"mu_s\":0.5,\"mu_r\":0.2,\"rpm\":1e1,\"drum_diameter_m\":null}]";

TEST_F(PredictFastPath, TheScannedBatchAnswersByteForByteAsTheJsonTreeDoes) {
  for (const std::string head : {"", R"("preset":"tiny",)", R"("model_version":0,)",
                                 R"("preset":"quick","model_version":0,)"}) {
    const std::string fast = "{" + head + R"("points":)" + kPoints + "}";
    ASSERT_TRUE(scan_json_batch(fast, kMaxBatchPoints)) << fast;
    // An escaped key means the same to nlohmann::json and is not the scanner's: the general path.
    std::string general = fast;
    general.replace(general.find("\"points\""), 8, R"("p\u006fints")");
    ASSERT_FALSE(scan_json_batch(general, kMaxBatchPoints));
    const Response a = post(fast), b = post(general);
    EXPECT_EQ(a.status, 200) << a.body;
    EXPECT_EQ(a.body, b.body);
    const json j = json::parse(a.body);
    EXPECT_EQ(j.at("n"), 10);
    EXPECT_EQ(j.at("n_failed"), 5);  // Fr >= 1, range, no rpm, null mu_r, the empty point
  }
}

TEST_F(PredictFastPath, TheScannerReadsNumbersAsNlohmannDoesAndLeavesTheRestToIt) {
  for (const char* number : {"0", "-0", "20", "0.35", "-0.0", "1e1", "1E-1", "2.5e+2",
                             "0.1234567890123456789012345", "123456789012345678901",
                             "1.7976931348623157e308"}) {
    const std::string body = std::string(R"({"points":[{"mu_s":)") + number + "}]}";
    const auto scanned = scan_json_batch(body, 10);
    ASSERT_TRUE(scanned) << number;
    const double want = json::parse(body)["points"][0]["mu_s"].get<double>();
    ASSERT_TRUE(scanned->points.at(0).mu_s);
    EXPECT_EQ(*scanned->points[0].mu_s, want) << number;
    EXPECT_EQ(std::signbit(*scanned->points[0].mu_s), std::signbit(want)) << number;
  }
  for (const char* body :
       {R"({"points":[{"mu_s":01}]})", R"({"points":[{"mu_s":1.}]})",
        R"({"points":[{"mu_s":.5}]})", R"({"points":[{"mu_s":+1}]})",
        R"({"points":[{"mu_s":NaN}]})", R"({"points":[{"mu_s":1e999}]})",
        R"({"points":[{"mu_s":"1"}]})", R"({"points":[{"mu_s":1,"mu_s":2}]})",
        R"({"points":[{"colour":1}]})", R"({"points":[{"m\u0075_s":1}]})",
        R"({"points":[{"mu_s":1}]} x)", R"({"points":[{"mu_s":1}],"points":[]})",
        R"({"points":[{"mu_s":1},]})", R"({"points":[5]})", R"({"points":{}})",
        R"({"preset":null,"points":[]})", R"({"model_version":1.0,"points":[]})",
        R"({"extra":1,"points":[]})", R"({"preset":"tiny"})", R"([])", ""}) {
    EXPECT_FALSE(scan_json_batch(body, 10)) << body;
  }
  std::string eleven = R"({"points":[{})";
  for (int i = 0; i < 10; ++i) eleven += ",{}";
  EXPECT_FALSE(scan_json_batch(eleven + "]}", 10));
  EXPECT_TRUE(scan_json_batch(R"({"points":[]})", 10));
}

TEST_F(PredictFastPath, ErrorsOfTheWholeBatchAreTheGeneralPathsOnes) {
  // What the scanner does not read is answered by the general path, with its errors.
  for (const char* body : {R"({"points":[{"mu_s":0.8,"mu_r":0.35,"rpm":20,"colour":1}]})",
                           R"({"points":5})", R"({"points":[5]})", R"({"preset":"huge","points":[]})",
                           R"({"model_version":99,"points":[]})"}) {
    const Response r = post(body);
    EXPECT_GE(r.status, 400) << body;
    EXPECT_TRUE(error_of(r).contains("code")) << r.body;
  }
  EXPECT_EQ(post(R"({"preset":"huge","points":[]})").status, 422);
  EXPECT_EQ(post(R"({"model_version":99,"points":[]})").status, 404);
  // A repeated key: nlohmann::json keeps the last one, and so the answer does.
  const std::string twice = R"({"points":[{"mu_s":0.1,"mu_r":0.35,"rpm":20,"mu_s":0.8}]})";
  ASSERT_FALSE(scan_json_batch(twice, 10));
  EXPECT_EQ(post(twice).body, post(R"({"points":[{"mu_s":0.8,"mu_r":0.35,"rpm":20}]})").body);
}

TEST_F(PredictFastPath, NdjsonLinesAnswerAsTheJsonBatchsPredictions) {
  const json points = json::parse(kPoints);
  std::string ndjson;
  for (const json& p : points) ndjson += p.dump() + "\n\n";  // blank lines are skipped
  ndjson += R"({"mu_s":0.8,"mu_r":0.35,"rpm":20,"colour":1})";  // not the scanner's: rejected
  EXPECT_EQ(error_of(post(ndjson, kNdjsonMediaType)).at("field"), "points[10].colour");
  ndjson.erase(ndjson.rfind('\n') + 1);
  for (const std::string query : {"", "?preset=tiny", "?model_version=0&preset=quick"}) {
    const std::string same_model =
        query.empty() ? R"("preset":"paper")"
        : query == "?preset=tiny" ? R"("preset":"tiny")"
                                  : R"("preset":"quick","model_version":0)";
    const std::string whole_text =
        post(std::string(R"({"points":)") + kPoints + "," + same_model + "}").body;
    const json whole = json::parse(whole_text);
    const std::vector<std::string> elements = written_predictions(whole_text);
    ASSERT_EQ(elements.size(), 10u) << whole_text;
    const Response r = post(ndjson, "application/x-ndjson; charset=utf-8", query);
    ASSERT_EQ(r.status, 200) << r.body;
    EXPECT_EQ(r.content_type, kNdjsonMediaType);
    std::vector<std::string> lines;
    for (std::size_t at = 0; at < r.body.size();) {
      const std::size_t end = r.body.find('\n', at);
      ASSERT_NE(end, std::string::npos);
      lines.push_back(r.body.substr(at, end - at));
      at = end + 1;
    }
    ASSERT_EQ(lines.size(), 11u);
    for (std::size_t i = 0; i < 10; ++i)  // byte for byte the JSON answer's element
      EXPECT_EQ(lines[i], elements[i]) << i;
    const json summary = json::parse(lines.back());
    EXPECT_EQ(summary, json({{"model_version", whole["model_version"]},
                             {"preset", whole["preset"]}, {"n", 10}, {"n_failed", 5}}));
  }
}

TEST_F(PredictFastPath, NdjsonRefusesABadLineAnUnknownQueryAndMoreThanItsLimit) {
  const Response bad = post("{\"mu_s\":0.8,\"mu_r\":0.35,\"rpm\":20}\n[1,\n", kNdjsonMediaType);
  EXPECT_EQ(bad.status, 400);
  EXPECT_EQ(error_of(bad).at("code"), "bad_json");
  EXPECT_EQ(error_of(bad).at("field"), "points[1]");
  const Response array = post("[1]\n", kNdjsonMediaType);
  EXPECT_EQ(array.status, 400);
  EXPECT_EQ(error_of(array).at("field"), "points[0]");
  const Response query = post("{}\n", kNdjsonMediaType, "?colour=1");
  EXPECT_EQ(query.status, 400);
  EXPECT_EQ(error_of(query).at("field"), "colour");
  std::string many;
  const std::string line = R"({"mu_s":0.5,"mu_r":0.1,"rpm":20})" "\n";
  for (std::size_t i = 0; i < kMaxNdjsonPoints; ++i) many += line;
  ASSERT_LE(many.size(), kMaxNdjsonBodyBytes);
  const Response full = post(many, kNdjsonMediaType);
  ASSERT_EQ(full.status, 200);
  EXPECT_NE(full.body.find(R"("n":100000,"n_failed":0})"), std::string::npos);
  const Response over = post(many + line, kNdjsonMediaType);
  EXPECT_EQ(over.status, 422);
  EXPECT_EQ(error_of(over).at("field"), "points");
}

TEST_F(PredictFastPath, AJsonBatchTakesTheModelFromTheQueryUnlessItNamesOne) {
  const std::string points = R"("points":[{"mu_s":0.8,"mu_r":0.35,"rpm":20}])";
  EXPECT_EQ(json::parse(post("{" + points + "}", "application/json", "?preset=tiny").body)
                .at("preset"),
            "tiny");
  EXPECT_EQ(json::parse(post(R"({"preset":"quick",)" + points + "}", "application/json",
                             "?preset=tiny")
                            .body)
                .at("preset"),
            "quick");
  EXPECT_EQ(error_of(post("{" + points + "}", "application/json", "?colour=1")).at("field"),
            "colour");
  EXPECT_EQ(error_of(post("{" + points + "}", "application/json", "?model_version=-1"))
                .at("field"),
            "model_version");
}

TEST_F(PredictFastPath, TheBodyLimitFollowsTheMediaType) {
  constexpr std::size_t kDefault = 1 << 20;
  EXPECT_EQ(router_.body_limit("POST", "/v1/predict", "application/x-ndjson", kDefault),
            kMaxNdjsonBodyBytes);
  EXPECT_EQ(router_.body_limit("POST", "/v1/predict?preset=tiny", " Application/X-NDJSON ; q=1",
                               kDefault),
            kMaxNdjsonBodyBytes);
  EXPECT_EQ(router_.body_limit("POST", "/v1/predict", "application/json", kDefault), kDefault);
  EXPECT_EQ(router_.body_limit("POST", "/v1/predict", "", kDefault), kDefault);
  EXPECT_EQ(router_.body_limit("GET", "/v1/predict", "application/x-ndjson", kDefault), kDefault);
  EXPECT_EQ(router_.body_limit("POST", "/v1/nothing", "application/x-ndjson", kDefault), kDefault);
}

}  // namespace
}  // namespace repose::api
