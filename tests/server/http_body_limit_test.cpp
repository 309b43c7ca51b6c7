// Issue 35: a route may take a longer body in one media type (POST /v1/predict's NDJSON batch,
// 8 MiB) while every other body keeps the server's 1 MiB. The server reads the header first and
// applies the route's limit for the request's Content-Type: too long is a 413 naming that limit,
// announced (Content-Length) or sent; an answer larger than the inline size is written from the
// handler's string, whole. Also run under ThreadSanitizer (the `tsan` preset).
#include <gtest/gtest.h>

#include <string>

#include "server/http_server.hpp"
#include "tests/server/http_client.hpp"

namespace repose::server {
namespace {

constexpr std::size_t kLongBody = 3u << 20;  // 3 MiB

class HttpBodyLimitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    api::Route sized{"POST",
                     "/sized",
                     [](const api::Request& r) {
                       api::Response out;
                       // An answer twice the body (a large one: written as the second buffer).
                       out.body = "\"" + r.body + r.body + "\"";
                       return out;
                     },
                     {"sized", {}, "", {200}}};
    sized.doc.body = {{"application/json", {}}, {"application/x-ndjson", {}, kLongBody}};
    router_.add(sized);
    server_ = std::make_unique<HttpServer>(router_, metrics_, false);
    server_->start("127.0.0.1", 0, 2);
  }
  void TearDown() override { server_->stop(); }

  api::Router router_;
  api::Metrics metrics_;
  std::unique_ptr<HttpServer> server_;
};

TEST_F(HttpBodyLimitTest, TheRoutesLimitHoldsForItsMediaTypeAndTheServersForTheRest) {
  const std::string two_mib(2u << 20, 'x');
  const auto ndjson = testing::http(server_->port(), "POST", "/sized", two_mib,
                                    {{"Content-Type", "application/x-ndjson"}});
  ASSERT_EQ(ndjson.status, 200);
  EXPECT_EQ(ndjson.body, "\"" + two_mib + two_mib + "\"");  // 4 MiB answer, every byte
  for (const char* type : {"application/json", ""}) {
    const auto json = testing::http(server_->port(), "POST", "/sized", two_mib,
                                    type[0] ? std::map<std::string, std::string>{{"Content-Type", type}}
                                            : std::map<std::string, std::string>{});
    EXPECT_EQ(json.status, 413) << type;
    EXPECT_NE(json.body.find("exceeds 1048576 bytes"), std::string::npos) << json.body;
  }
  const auto over = testing::http(server_->port(), "POST", "/sized", std::string(kLongBody + 1, 'x'),
                                  {{"Content-Type", "application/x-ndjson"}});
  EXPECT_EQ(over.status, 413);
  EXPECT_NE(over.body.find("exceeds " + std::to_string(kLongBody) + " bytes"), std::string::npos)
      << over.body;
  // Announced only: refused from the header, with the server's limit for the route's default.
  testing::HttpConnection c(server_->port());
  const auto announced = c.request_head_only("POST", "/sized", (1u << 20) + 1);
  EXPECT_EQ(announced.status, 413);
}

TEST_F(HttpBodyLimitTest, KeepAliveGoesOnAfterALargeAnswer) {
  testing::HttpConnection c(server_->port());
  const std::string body(100000, 'y');
  for (int i = 0; i < 3; ++i) {
    const auto reply = c.request("POST", "/sized", body, {{"Content-Type", "application/x-ndjson"}});
    ASSERT_EQ(reply.status, 200);
    EXPECT_EQ(reply.body.size(), 2 * body.size() + 2);
    const auto small = c.request("POST", "/sized", "ab");
    ASSERT_EQ(small.status, 200);
    EXPECT_EQ(small.body, "\"abab\"");
  }
}

}  // namespace
}  // namespace repose::server
