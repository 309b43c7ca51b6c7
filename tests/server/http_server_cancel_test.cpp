// Long-running work of the HTTP server (Route::long_running, a diagnosis) and the clients and
// shutdowns that make it moot: a client that hangs up mid-work has its work stopped and the
// compute thread freed within a bounded time, queued work of a client that left never starts,
// and stop() ends running and queued work at once (each still-connected client answered 503).
// Also run under ThreadSanitizer (the `tsan` preset).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "api/error.hpp"
#include "server/http_server.hpp"
#include "tests/server/http_client.hpp"

namespace repose::server {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

api::Response json_answer(std::string body) {
  api::Response out;
  out.body = std::move(body);
  return out;
}

const std::string kWork = "GET /work HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";

// One io thread, so one compute thread: a second long request waits for the first.
class LongWorkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Up to 20 s of "work" in 1 ms slices, stopping when the request's stop token is requested.
    router_.add({"GET",
                 "/work",
                 [this](const api::Request& r) {
                   ++started_;
                   const auto deadline = Clock::now() + 20s;
                   while (Clock::now() < deadline) {
                     if (r.stop.stop_requested()) {
                       stopped_at_ = Clock::now().time_since_epoch().count();
                       ++stopped_;
                       throw api::ApiError(503, "cancelled", "stopped");
                     }
                     std::this_thread::sleep_for(1ms);
                   }
                   return json_answer("{\"done\":true}");
                 },
                 {"work", {}, "", {200}},
                 false,
                 true});
    router_.add({"GET",
                 "/brief",
                 [](const api::Request&) {
                   std::this_thread::sleep_for(200ms);
                   return json_answer("{\"brief\":true}");
                 },
                 {"brief", {}, "", {200}},
                 false,
                 true});
    router_.add({"GET",
                 "/echo",
                 [](const api::Request&) { return json_answer("{}"); },
                 {"echo", {}, "", {200}}});
    server_ = std::make_unique<HttpServer>(router_, metrics_, false);
    server_->start("127.0.0.1", 0, 1);
  }
  void TearDown() override { server_->stop(); }

  void wait_started(int n) {
    const auto deadline = Clock::now() + 5s;
    while (started_.load() < n && Clock::now() < deadline) std::this_thread::sleep_for(1ms);
    ASSERT_EQ(started_.load(), n);
  }

  api::Router router_;
  api::Metrics metrics_;
  std::unique_ptr<HttpServer> server_;
  std::atomic<int> started_{0};
  std::atomic<int> stopped_{0};
  std::atomic<Clock::rep> stopped_at_{0};
};

TEST_F(LongWorkTest, AClientHangingUpStopsItsWorkAndFreesTheComputeThread) {
  auto client = std::make_unique<testing::HttpConnection>(server_->port());
  client->send(kWork);
  wait_started(1);
  const auto closed = Clock::now();
  client.reset();  // the client hangs up mid-work
  const auto deadline = closed + 5s;
  while (stopped_.load() < 1 && Clock::now() < deadline) std::this_thread::sleep_for(1ms);
  ASSERT_EQ(stopped_.load(), 1) << "the work of a client that hung up went on";
  const auto noticed = Clock::time_point(Clock::duration(stopped_at_.load()));
  EXPECT_LT(noticed - closed, 200ms);
  // The compute thread is free again: the next long request starts at once.
  testing::HttpConnection next(server_->port());
  next.send(kWork);
  wait_started(2);
  EXPECT_LT(Clock::now() - closed, 500ms);
}

TEST_F(LongWorkTest, QueuedWorkOfAClientThatLeftNeverStarts) {
  auto first = std::make_unique<testing::HttpConnection>(server_->port());
  first->send(kWork);
  wait_started(1);
  std::vector<std::unique_ptr<testing::HttpConnection>> queued;
  for (int i = 0; i < 3; ++i) {
    queued.push_back(std::make_unique<testing::HttpConnection>(server_->port()));
    queued.back()->send(kWork);
  }
  std::this_thread::sleep_for(50ms);  // the three wait behind the first
  queued.clear();                     // and hang up, then the first does
  std::this_thread::sleep_for(50ms);
  first.reset();
  // A client still connected: its work is the next to start, none of the three before it.
  testing::HttpConnection last(server_->port());
  last.send(kWork);
  wait_started(2);
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(started_.load(), 2) << "work of clients that had left was started";
  EXPECT_EQ(stopped_.load(), 1);
}

// While long work is computed the session reads ahead to notice a hang-up; a request the client
// sent meanwhile on the same keep-alive connection is kept and answered next.
TEST_F(LongWorkTest, ARequestSentWhileLongWorkRunsIsAnsweredNext) {
  testing::HttpConnection conn(server_->port());
  conn.send("GET /brief HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  std::this_thread::sleep_for(50ms);
  conn.send("GET /echo HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  const auto brief = conn.read();
  EXPECT_EQ(brief.status, 200);
  EXPECT_EQ(brief.body, "{\"brief\":true}");
  EXPECT_EQ(conn.read().status, 200);
  EXPECT_EQ(conn.request("GET", "/brief").status, 200);
}

// Five clients wait for long work (one running, four queued) when the server stops: stop()
// returns within a second, and every client gets a 503 cancelled answer.
TEST_F(LongWorkTest, StopEndsRunningAndQueuedWorkAtOnceAndAnswersEveryClient) {
  std::vector<std::unique_ptr<testing::HttpConnection>> clients;
  for (int i = 0; i < 5; ++i) {
    clients.push_back(std::make_unique<testing::HttpConnection>(server_->port()));
    clients.back()->send(kWork);
  }
  wait_started(1);
  std::atomic<int> cancelled{0};
  std::vector<std::thread> readers;
  for (auto& c : clients) {
    readers.emplace_back([&cancelled, &c] {
      const auto reply = c->read();
      if (reply.status == 503 && reply.body.find("\"cancelled\"") != std::string::npos) ++cancelled;
      c.reset();  // a client closes after a Connection: close answer
    });
  }
  const auto asked = Clock::now();
  server_->stop();
  const auto took = Clock::now() - asked;
  for (auto& t : readers) t.join();
  EXPECT_LT(took, 1s);
  EXPECT_EQ(cancelled.load(), 5);
  EXPECT_EQ(started_.load(), 1);
}

}  // namespace
}  // namespace repose::server
