// The HTTP server in-process: many concurrent keep-alive clients, malformed requests answered
// with a JSON 400, and stop() while answers are in flight (each request already received gets
// its whole answer). Also run under ThreadSanitizer (the `tsan` preset).
#include "server/http_server.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "tests/server/http_client.hpp"

namespace repose::server {
namespace {

using namespace std::chrono_literals;

class HttpServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    router_.add({"GET",
                 "/echo/{id}",
                 [](const api::Request& r) {
                   api::Response out;
                   out.body = "{\"id\":\"" + r.path_params.at("id") + "\"}";
                   return out;
                 },
                 {"echo", {}, "", {200}}});
    router_.add({"GET",
                 "/slow",
                 [this](const api::Request&) {
                   ++slow_started_;
                   std::this_thread::sleep_for(300ms);
                   api::Response out;
                   out.body = "{\"slow\":true}";
                   return out;
                 },
                 {"slow", {}, "", {200}}});
    router_.add({"GET",
                 "/long",
                 [this](const api::Request&) {
                   ++long_started_;
                   std::this_thread::sleep_for(600ms);
                   api::Response out;
                   out.body = "{\"long\":true}";
                   return out;
                 },
                 {"long", {}, "", {200}},
                 false,
                 true});
    server_ = std::make_unique<HttpServer>(router_, metrics_, false);
    server_->start("127.0.0.1", 0, 4);
  }
  void TearDown() override { server_->stop(); }

  api::Router router_;
  api::Metrics metrics_;
  std::unique_ptr<HttpServer> server_;
  std::atomic<int> slow_started_{0};
  std::atomic<int> long_started_{0};
};

TEST_F(HttpServerTest, ConcurrentKeepAliveClientsEachGetTheirOwnAnswers) {
  std::atomic<int> wrong{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < 8; ++c) {
    clients.emplace_back([&, c] {
      testing::HttpConnection conn(server_->port());
      for (int i = 0; i < 50; ++i) {
        const std::string id = std::to_string(c) + "-" + std::to_string(i);
        const auto reply = conn.request("GET", "/echo/" + id, {}, {{"Connection", "keep-alive"}});
        if (reply.status != 200 || reply.body != "{\"id\":\"" + id + "\"}") ++wrong;
      }
    });
  }
  for (auto& t : clients) t.join();
  EXPECT_EQ(wrong.load(), 0);
}

// Issue 30, item 8: HEAD got a 405 with a body, so a keep-alive client read that body as the
// start of its next answer.
TEST_F(HttpServerTest, HeadAnswersAsGetWithoutABodyAndTheConnectionGoesOn) {
  testing::HttpConnection conn(server_->port());
  const auto get = conn.request("GET", "/echo/x", {}, {{"Connection", "keep-alive"}});
  ASSERT_EQ(get.status, 200);
  const auto head = conn.request("HEAD", "/echo/x", {}, {{"Connection", "keep-alive"}});
  EXPECT_EQ(head.status, 200);
  EXPECT_EQ(head.headers.at("content-length"), std::to_string(get.body.size()));
  EXPECT_EQ(head.headers.at("etag"), get.headers.at("etag"));
  EXPECT_EQ(head.headers.at("x-content-type-options"), "nosniff");
  EXPECT_TRUE(head.body.empty());
  // The next answer on the same connection is whole and its own (no stray body bytes before it).
  const auto next = conn.request("GET", "/echo/y", {}, {{"Connection", "keep-alive"}});
  EXPECT_EQ(next.status, 200);
  EXPECT_EQ(next.body, "{\"id\":\"y\"}");
  EXPECT_EQ(conn.request("HEAD", "/nowhere").status, 404);
}

// Issue 34 item 8: a 405 says which methods the path has.
TEST_F(HttpServerTest, AMethodNotAllowedSaysWhichAre) {
  testing::HttpConnection conn(server_->port());
  const auto reply = conn.request("POST", "/echo/x", "{}");
  EXPECT_EQ(reply.status, 405);
  EXPECT_EQ(reply.headers.at("allow"), "GET");
}

TEST_F(HttpServerTest, MalformedRequestsGetAJsonBadRequest) {
  for (const char* raw :
       {"GARBAGE\r\n\r\n", "GET / HTTP/9.1\r\n\r\n",
        "GET / HTTP/1.1\r\nContent-Length: 5\r\nContent-Length: 7\r\n\r\nhello"}) {
    testing::HttpConnection conn(server_->port());
    const auto reply = conn.raw(raw);
    EXPECT_EQ(reply.status, 400) << raw;
    EXPECT_NE(reply.body.find("\"code\":\"bad_request\""), std::string::npos) << reply.body;
  }
  // Bytes that decode to invalid UTF-8 are refused before any handler sees them.
  testing::HttpConnection conn(server_->port());
  EXPECT_EQ(conn.request("GET", "/echo/%FF").status, 400);
}

// Issue 30 item 10: an HTTP/1.1 request without Host was answered (RFC 9112 3.2 says 400).
TEST_F(HttpServerTest, AnHttp11RequestNeedsExactlyOneHostLine) {
  for (const char* raw :
       {"GET /echo/x HTTP/1.1\r\n\r\n", "GET /echo/x HTTP/1.1\r\nHost: a\r\nHost: b\r\n\r\n"}) {
    testing::HttpConnection conn(server_->port());
    const auto reply = conn.raw(raw);
    EXPECT_EQ(reply.status, 400) << raw;
    EXPECT_NE(reply.body.find("\"field\":\"Host\""), std::string::npos) << reply.body;
  }
  testing::HttpConnection http10(server_->port());
  EXPECT_EQ(http10.raw("GET /echo/x HTTP/1.0\r\n\r\n").status, 200);
}

// Issue 30 item 10: only the first If-None-Match line counted.
TEST_F(HttpServerTest, EveryIfNoneMatchLineCounts) {
  testing::HttpConnection conn(server_->port());
  const auto get = conn.request("GET", "/echo/x", {}, {{"Connection", "keep-alive"}});
  ASSERT_EQ(get.status, 200);
  const std::string etag = get.headers.at("etag");
  const auto again = conn.raw(
      "GET /echo/x HTTP/1.1\r\nHost: 127.0.0.1\r\nIf-None-Match: \"other\"\r\n"
      "If-None-Match: " +
      etag + "\r\n\r\n");
  EXPECT_EQ(again.status, 304);
}

TEST_F(HttpServerTest, StopAnswersEveryRequestAlreadyReceived) {
  constexpr int kClients = 6;
  std::atomic<int> answered{0}, failed{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c) {
    clients.emplace_back([&] {
      try {
        testing::HttpConnection conn(server_->port());
        const auto reply = conn.request("GET", "/slow");
        if (reply.status == 200 && reply.body == "{\"slow\":true}")
          ++answered;
        else
          ++failed;
      } catch (const std::exception&) {
        ++failed;
      }
    });
  }
  // Every handler is running (the requests were received) when stop() begins.
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (slow_started_.load() < kClients && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_EQ(slow_started_.load(), kClients);
  // An idle keep-alive connection is closed by stop(), not waited for.
  testing::HttpConnection idle(server_->port());
  const auto t0 = std::chrono::steady_clock::now();
  server_->stop();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
  for (auto& t : clients) t.join();
  EXPECT_EQ(answered.load(), kClients);
  EXPECT_EQ(failed.load(), 0);
}

// A request whose bytes have arrived while every io thread is busy is not "idle": stop() answers
// it too (once, such requests were dropped with their connection).
TEST_F(HttpServerTest, StopAnswersARequestWaitingForABusyIoThread) {
  HttpServer one(router_, metrics_, false);
  one.start("127.0.0.1", 0, 1);
  testing::HttpConnection waiting(one.port());
  ASSERT_EQ(waiting.request("GET", "/echo/first").status, 200);  // accepted, now idle
  std::thread slow([&] {
    testing::HttpConnection c(one.port());
    EXPECT_EQ(c.request("GET", "/slow").status, 200);
  });
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (slow_started_.load() < 1 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(2ms);
  }
  ASSERT_EQ(slow_started_.load(), 1);
  // The only io thread is in the slow handler: this request waits in the socket.
  waiting.send("GET /echo/second HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  one.stop();
  const auto reply = waiting.read();
  EXPECT_EQ(reply.status, 200);
  EXPECT_EQ(reply.body, "{\"id\":\"second\"}");
  slow.join();
}

// A long-running route is answered on a compute thread: with a single io thread, quick requests
// are answered while it runs, and stop() right after still writes its answer (the io thread must
// not run out of work while no socket operation is pending).
TEST_F(HttpServerTest, ALongRunningRouteLeavesTheIoThreadFree) {
  HttpServer one(router_, metrics_, false);
  one.start("127.0.0.1", 0, 1);
  std::thread long_client([&] {
    testing::HttpConnection c(one.port());
    const auto reply = c.request("GET", "/long");
    EXPECT_EQ(reply.status, 200);
    EXPECT_EQ(reply.body, "{\"long\":true}");
  });
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (long_started_.load() < 1 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(2ms);
  }
  ASSERT_EQ(long_started_.load(), 1);
  const auto asked = std::chrono::steady_clock::now();
  testing::HttpConnection quick(one.port());
  EXPECT_EQ(quick.request("GET", "/echo/during").status, 200);
  EXPECT_LT(std::chrono::steady_clock::now() - asked, 400ms);  // not behind the 600 ms handler
  one.stop();
  long_client.join();
}

}  // namespace
}  // namespace repose::server
