// Tests against the real `repose serve` binary (serve_fixture.hpp): prediction after a refit,
// every error code, the bearer token, the OpenAPI document and sweeps.
#include "serve_fixture.hpp"

namespace repose::testing {
namespace {

TEST_F(ServeTest, PredictSwitchesToTheRefitModel) {
  start({"--workers", "1", "--threads-per-job", "1", "--min-fit-results", "6"});
  const std::string q = "/v1/predict?mu_s=0.5&mu_r=0.2&rpm=15&preset=quick";
  const json before = get_json(q);
  EXPECT_EQ(before.at("model_version"), 0);
  // Results of eq. 3 with every coefficient as printed except a = 25: the refit must move the
  // prediction from the paper value (a = 19.07) to the a = 25 one.
  std::string csv = "rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n";
  auto law = [](double rpm, double ms, double mr) {
    const double w = rpm * 2 * 3.141592653589793 / 60;
    const double fr = std::sqrt(w * w * 0.14 / (2 * 9.81));
    return 25.0 * (1 + 0.82 * fr) *
           (1 + 1.37 * ms * ms * (mr + 0.11) / ((ms * ms + 0.02) * (mr + 0.35)));
  };
  for (double rpm : {5.0, 10.0, 20.0, 30.0})
    for (double ms : {0.2, 0.5, 0.8})
      for (double mr : {0.1, 0.35}) {
        csv += std::to_string(rpm) + "," + std::to_string(ms) + "," + std::to_string(mr) + "," +
               std::to_string(law(rpm, ms, mr)) + ",0.3\n";
      }
  const auto imported = call("POST", "/v1/results/import?preset=quick&source=synthetic", csv);
  ASSERT_EQ(imported.status, 200) << imported.body;
  json after;
  for (int i = 0; i < 200; ++i) {
    after = get_json(q);
    if (after.at("model_version") != 0) break;
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_NE(after.at("model_version"), 0) << server_->log();
  EXPECT_NEAR(after.at("aor_deg").get<double>(), law(15, 0.5, 0.2), 0.1);
  EXPECT_GT(std::abs(before.at("aor_deg").get<double>() - law(15, 0.5, 0.2)), 3.0);
  // Other presets still use the reference model.
  EXPECT_EQ(get_json("/v1/predict?mu_s=0.5&mu_r=0.2&rpm=15").at("model_version"), 0);
  const json model = get_json("/v1/model?preset=quick");
  EXPECT_EQ(model.at("version"), after.at("model_version"));
  EXPECT_EQ(model.at("n"), 24);
  const json versions = get_json("/v1/model/versions?preset=quick");
  EXPECT_EQ(versions.at("versions").size(), 2u);  // version 0 and the fit
}

TEST_F(ServeTest, EveryErrorCode) {
  start();
  auto code = [&](const HttpReply& r) { return json::parse(r.body).at("error"); };
  const auto bad_json = call("POST", "/v1/jobs", "{\"preset\":");
  EXPECT_EQ(bad_json.status, 400);
  EXPECT_EQ(code(bad_json).at("code"), "bad_json");
  const auto unknown_field = call("POST", "/v1/jobs", R"({"preset":"tiny","colour":"red"})");
  EXPECT_EQ(unknown_field.status, 400);
  EXPECT_EQ(code(unknown_field).at("field"), "colour");
  const auto not_found = call("GET", "/v1/jobs/99999");
  EXPECT_EQ(not_found.status, 404);
  EXPECT_EQ(code(not_found).at("code"), "not_found");
  EXPECT_EQ(call("GET", "/v1/nowhere").status, 404);
  EXPECT_EQ(call("PUT", "/v1/jobs").status, 405);
  const auto range = call("POST", "/v1/jobs", R"({"preset":"tiny","mu_s":-3})");
  EXPECT_EQ(range.status, 422);
  EXPECT_EQ(code(range).at("field"), "mu_s");
  const auto query = call("GET", "/v1/predict?mu_s=0.5&mu_r=0.2&rpm=500");
  EXPECT_EQ(query.status, 422);
  EXPECT_EQ(code(query).at("field"), "rpm");
  // 413: a body over 1 MiB, answered as soon as the header announces it.
  {
    HttpConnection c(server_->port());
    const auto big = c.request_head_only("POST", "/v1/jobs", (1u << 20) + 1);
    EXPECT_EQ(big.status, 413);
    EXPECT_EQ(json::parse(big.body).at("error").at("code"), "too_large");
  }
  // A full 2 MiB body sent anyway still gets its 413.
  const auto big_sent = call("POST", "/v1/jobs", std::string(2u << 20, 'x'));
  EXPECT_EQ(big_sent.status, 413);
  // 409: cancelling a job that has already finished.
  const auto posted = call("POST", "/v1/jobs", tiny_job(0.3));
  const auto id = json::parse(posted.body).at("id").get<std::int64_t>();
  EXPECT_LT(call("DELETE", "/v1/jobs/" + std::to_string(id)).status, 300);
  ASSERT_EQ(wait_job(id, "cancelled", 10s).at("status"), "cancelled");
  const auto conflict = call("DELETE", "/v1/jobs/" + std::to_string(id));
  EXPECT_EQ(conflict.status, 409);
  EXPECT_EQ(code(conflict).at("code"), "conflict");
  // Keep-alive: several requests on one connection.
  HttpConnection keep(server_->port());
  for (int i = 0; i < 5; ++i) EXPECT_EQ(keep.request("GET", "/v1/health").status, 200);
}

// The Idempotency-Key header as a client sends it over HTTP (issue 34 item 8): the retry of a
// forced post answers the first job, another body with the key is refused, and the label and
// the campaign filter come back over the wire.
TEST_F(ServeTest, AnIdempotencyKeyMakesARetriedPostSafe) {
  start();
  const std::map<std::string, std::string> keyed = {{"Content-Type", "application/json"},
                                                    {"Idempotency-Key", "9b2e-retry"}};
  const std::string body = R"({"preset":"tiny","mu_s":0.4,"force":true,"label":"kiln-7"})";
  const auto first = call("POST", "/v1/jobs", body, keyed);
  ASSERT_EQ(first.status, 202) << first.body;
  const auto again = call("POST", "/v1/jobs", body, keyed);
  EXPECT_EQ(again.status, 200) << again.body;
  EXPECT_EQ(json::parse(again.body).at("id"), json::parse(first.body).at("id"));
  EXPECT_TRUE(json::parse(again.body).at("replayed").get<bool>());
  const auto other = call("POST", "/v1/jobs", R"({"preset":"tiny","mu_s":0.6})", keyed);
  EXPECT_EQ(other.status, 422);
  EXPECT_EQ(json::parse(other.body).at("error").at("code"), "idempotency_key_reused");
  const json campaign = get_json("/v1/jobs?label=kiln-7");
  EXPECT_EQ(campaign.at("total"), 1);
  EXPECT_EQ(campaign.at("jobs").at(0).at("label"), "kiln-7");
}

TEST_F(ServeTest, TokenIsRequiredOnMutatingRequests) {
  { std::ofstream(dir_ / "token") << "abc123\n"; }
  start({"--workers", "1", "--threads-per-job", "1", "--token-file", (dir_ / "token").string()});
  EXPECT_EQ(call("POST", "/v1/jobs", tiny_job()).status, 401);
  EXPECT_EQ(call("POST", "/v1/jobs", tiny_job(), {{"Authorization", "Bearer nope"}}).status, 401);
  EXPECT_EQ(call("POST", "/v1/jobs", tiny_job(), {{"Authorization", "Bearer abc123"}}).status, 202);
  EXPECT_EQ(call("DELETE", "/v1/jobs/1").status, 401);
  EXPECT_EQ(call("GET", "/v1/jobs/1").status, 200);
  EXPECT_EQ(call("GET", "/v1/predict?mu_s=0.5&mu_r=0.2&rpm=10").status, 200);
}

TEST_F(ServeTest, NonLoopbackWithoutTokenRefusesToStart) {
  ServerProcess open_server(dir_, {}, "0.0.0.0");
  EXPECT_THROW(open_server.start(), std::runtime_error);
  EXPECT_NE(open_server.log().find("refusing to bind 0.0.0.0"), std::string::npos);
}

TEST_F(ServeTest, OpenApiListsEveryRoute) {
  start();
  const json doc = get_json("/openapi.json");
  EXPECT_EQ(doc.at("openapi"), "3.1.0");
  const std::vector<std::pair<std::string, std::string>> routes = {{"get", "/v1/health"},
                                                                   {"post", "/v1/jobs"},
                                                                   {"get", "/v1/jobs"},
                                                                   {"get", "/v1/jobs/{id}"},
                                                                   {"get", "/v1/jobs/{id}/series"},
                                                                   {"delete", "/v1/jobs/{id}"},
                                                                   {"post", "/v1/sweeps"},
                                                                   {"get", "/v1/sweeps/{id}"},
                                                                   {"get", "/v1/results"},
                                                                   {"post", "/v1/results/import"},
                                                                   {"get", "/v1/model"},
                                                                   {"get", "/v1/model/versions"},
                                                                   {"get", "/v1/predict"},
                                                                   {"post", "/v1/predict"},
                                                                   {"get", "/v1/predict/rpm"},
                                                                   {"post", "/v1/calibrate"},
                                                                   {"get", "/metrics"},
                                                                   {"get", "/openapi.json"}};
  for (const auto& [method, path] : routes) {
    ASSERT_TRUE(doc.at("paths").contains(path)) << path;
    EXPECT_TRUE(doc["paths"][path].contains(method)) << method << " " << path;
  }
  // And every documented GET path is routed (a 404 may only say that the resource its path
  // parameter names is missing, naming that parameter).
  for (const auto& [path, ops] : doc.at("paths").items()) {
    if (!ops.contains("get")) continue;
    std::string target = path, param;
    if (auto at = target.find('{'); at != std::string::npos) {
      const auto end = target.find('}', at);
      param = target.substr(at + 1, end - at - 1);
      target.replace(at, end - at + 1, "1");
    }
    const auto r = call("GET", target);
    if (r.status == 404) {
      EXPECT_EQ(json::parse(r.body)["error"]["field"], param) << path;
    }
  }
  const auto metrics = call("GET", "/metrics");
  EXPECT_NE(metrics.body.find("repose_queue_depth"), std::string::npos);
  EXPECT_NE(metrics.body.find("repose_http_request_duration_seconds_bucket"), std::string::npos);
}

TEST_F(ServeTest, SweepCreatesItsJobs) {
  start();
  const auto r = call("POST", "/v1/sweeps",
                      R"({"preset":"tiny","grid":{"mu_s":[0.3,0.6],"mu_r":[0.1],"rpm":[10,20]}})");
  ASSERT_EQ(r.status, 202) << r.body;
  const json sweep = json::parse(r.body);
  EXPECT_EQ(sweep.at("job_ids").size(), 4u);
  const json got = get_json("/v1/sweeps/" + std::to_string(sweep.at("id").get<int>()));
  EXPECT_EQ(got.at("total"), 4);
  int sum = 0;
  for (const auto& [k, v] : got.at("counts").items()) sum += v.get<int>();
  EXPECT_EQ(sum, 4);
  const auto bad = call("POST", "/v1/sweeps", R"({"preset":"tiny","design":"sobol","n":100000})");
  EXPECT_EQ(bad.status, 422);
}

TEST_F(ServeTest, AWarmSweepBranchesEachJobFromTheFlowBeforeIt) {
  start();
  const json body = {{"base", short_tiny(0.5, 0.1, 20)},
                     {"warm_start", true},
                     {"grid", {{"mu_s", {0.3, 0.6}}, {"mu_r", {0.1}}, {"rpm", {20}}}}};
  const auto r = call("POST", "/v1/sweeps", body.dump());
  ASSERT_EQ(r.status, 202) << r.body;
  const json ids = json::parse(r.body).at("job_ids");
  ASSERT_EQ(ids.size(), 2u);
  const json first = wait_job(ids[0], "done");
  const json second = wait_job(ids[1], "done");
  ASSERT_EQ(first.at("status"), "done") << first.dump();
  ASSERT_EQ(second.at("status"), "done") << second.dump();
  EXPECT_TRUE(first["result"]["warm_start_job_id"].is_null()) << "nothing had run before it";
  EXPECT_EQ(second["result"]["warm_start_job_id"], ids[0]);
  // Each warm-start job leaves its flow for the next; a cold job of the branch neither takes one
  // nor leaves one.
  const auto cold = call("POST", "/v1/jobs", tiny_job(0.4, 0.1, 20));
  const json third = wait_job(json::parse(cold.body).at("id"), "done");
  ASSERT_EQ(third.at("status"), "done") << third.dump();
  EXPECT_TRUE(third["result"]["warm_start_job_id"].is_null());
  int flows = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir_ / "flows"))
    flows += e.is_regular_file() && e.path().extension() == ".flow";
  EXPECT_EQ(flows, 2);
}

}  // namespace
}  // namespace repose::testing
