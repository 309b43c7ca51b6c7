// Issue 35: Metrics counts each thread in its own shard; /metrics adds the shards up, so counts
// from many threads at once are all there, each request once.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "api/system_routes.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

class MetricsShards : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_system_routes(router_, *context_, metrics_);
  }
};

TEST_F(MetricsShards, CountsFromManyThreadsAddUp) {
  constexpr int kThreads = 12, kEach = 2000;  // more threads than shards: some share one
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([this, t] {
      for (int i = 0; i < kEach; ++i) {
        metrics_.record("GET", "/v1/predict", 200, 0.0003);
        if (t % 3 == 0) metrics_.record(std::string("POST"), std::string("/v1/predict"), 422, 0.02);
      }
    });
  }
  for (auto& t : threads) t.join();
  const std::string body = call("GET", "/metrics").body;
  const int posts = 4 * kEach;  // threads 0, 3, 6, 9
  EXPECT_NE(body.find("repose_http_requests_total{method=\"GET\",route=\"/v1/predict\",status="
                      "\"200\"} " + std::to_string(kThreads * kEach) + "\n"),
            std::string::npos)
      << body;
  EXPECT_NE(body.find("repose_http_requests_total{method=\"POST\",route=\"/v1/predict\",status="
                      "\"422\"} " + std::to_string(posts) + "\n"),
            std::string::npos);
  EXPECT_NE(body.find("repose_http_request_duration_seconds_count " +
                      std::to_string(kThreads * kEach + posts) + "\n"),
            std::string::npos);
  EXPECT_NE(body.find("repose_http_request_duration_seconds_bucket{le=\"0.0005\"} " +
                      std::to_string(kThreads * kEach) + "\n"),
            std::string::npos);
  EXPECT_NE(body.find("repose_http_request_duration_seconds_bucket{le=\"0.025\"} " +
                      std::to_string(kThreads * kEach + posts) + "\n"),
            std::string::npos);
}

}  // namespace
}  // namespace repose::api
