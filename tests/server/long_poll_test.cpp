// The long-poll of GET /v1/jobs/{id}?wait_s= over real sockets, against the HTTP server with the
// job routes and a store: a waiting client is answered as soon as its job ends (the job queue's
// end reaching the waiting session through service::JobEvents), or at its deadline; while it
// waits, the one io thread answers other clients; a client that hangs up leaves no listener, and
// stop() answers a waiting client at once. Also run under ThreadSanitizer (the `tsan` preset).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <future>
#include <memory>
#include <string>
#include <thread>

#include "api/job_routes.hpp"
#include "server/http_server.hpp"
#include "service/app.hpp"
#include "service/job_events.hpp"
#include "tests/server/http_client.hpp"

namespace repose::server {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

class LongPollTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("repose_long_poll_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    store_ = std::make_unique<storage::Store>((dir_ / "t.db").string());
    store_->jobs().set_on_finished([this](std::int64_t) { events_.notify(); });
    app_ = std::make_unique<service::App>(service::App{*store_, models_, {}, "test-version"});
    api::add_job_routes(router_, *app_);
    server_ = std::make_unique<HttpServer>(router_, metrics_, false);
    server_->set_job_events(&events_);
    server_->start("127.0.0.1", 0, 1);  // one io thread: a wait that held it would block all
    job_id_ = json::parse(post(R"({"preset":"tiny","mu_s":0.5,"mu_r":0.1,"rpm":20})").body)
                  .at("id")
                  .get<std::int64_t>();
  }
  void TearDown() override {
    server_->stop();
    server_.reset();
    app_.reset();
    store_.reset();
    std::filesystem::remove_all(dir_);
  }

  testing::HttpReply post(const std::string& body) {
    return testing::http(server_->port(), "POST", "/v1/jobs", body,
                         {{"Content-Type", "application/json"}});
  }
  std::string job_path() const { return "/v1/jobs/" + std::to_string(job_id_); }
  // Runs the job to done, as a worker would.
  void finish_job() {
    const auto job = store_->jobs().claim_next();
    ASSERT_TRUE(job);
    storage::ResultRecord r;
    r.preset = job->preset;
    r.aor_mean_deg = 38.5;
    r.engine_version = "test";
    r.contact_law = "test";
    store_->jobs().complete(job->id, r, {});
  }
  bool listeners_drop_to_zero_within(std::chrono::milliseconds limit) {
    const auto deadline = Clock::now() + limit;
    while (Clock::now() < deadline) {
      if (events_.listeners() == 0) return true;
      std::this_thread::sleep_for(5ms);
    }
    return events_.listeners() == 0;
  }

  std::filesystem::path dir_;
  std::unique_ptr<storage::Store> store_;
  service::ModelRegistry models_;
  service::JobEvents events_;
  std::unique_ptr<service::App> app_;
  api::Router router_;
  api::Metrics metrics_;
  std::unique_ptr<HttpServer> server_;
  std::int64_t job_id_ = 0;
};

TEST_F(LongPollTest, AWaitingClientIsAnsweredAsSoonAsItsJobEnds) {
  const auto start = Clock::now();
  auto waiting = std::async(std::launch::async, [&] {
    return testing::http(server_->port(), "GET", job_path() + "?wait_s=20");
  });
  // The wait holds no thread: the one io thread answers another client meanwhile, at once.
  const auto until_registered = Clock::now() + 5s;
  while (events_.listeners() == 0 && Clock::now() < until_registered)
    std::this_thread::sleep_for(5ms);
  ASSERT_EQ(events_.listeners(), 1u);
  const auto other_start = Clock::now();
  const auto other = testing::http(server_->port(), "GET", job_path());
  EXPECT_EQ(other.status, 200);
  EXPECT_EQ(json::parse(other.body).at("status"), "queued");
  EXPECT_LT(seconds_since(other_start), 2.0);
  ASSERT_EQ(waiting.wait_for(200ms), std::future_status::timeout);  // still waiting
  const auto ended = Clock::now();
  finish_job();
  ASSERT_EQ(waiting.wait_for(5s), std::future_status::ready);
  const auto reply = waiting.get();
  EXPECT_LT(seconds_since(ended), 3.0);    // answered on the job's end,
  EXPECT_LT(seconds_since(start), 15.0);   // far before its 20 s deadline
  EXPECT_EQ(reply.status, 200) << reply.body;
  const json job = json::parse(reply.body);
  EXPECT_EQ(job.at("status"), "done");
  EXPECT_DOUBLE_EQ(job.at("result").at("aor_mean_deg").get<double>(), 38.5);
  EXPECT_TRUE(listeners_drop_to_zero_within(2s));
}

TEST_F(LongPollTest, AWaitEndsAtItsDeadlineWithTheJobAsItStands) {
  const auto start = Clock::now();
  const auto reply = testing::http(server_->port(), "GET", job_path() + "?wait_s=0.6");
  const double took = seconds_since(start);
  EXPECT_EQ(reply.status, 200);
  EXPECT_EQ(json::parse(reply.body).at("status"), "queued");
  EXPECT_GE(took, 0.55);
  EXPECT_LT(took, 5.0);
  EXPECT_TRUE(listeners_drop_to_zero_within(2s));
}

TEST_F(LongPollTest, AnEndedJobIsAnsweredWithoutWaiting) {
  finish_job();
  const auto start = Clock::now();
  const auto reply = testing::http(server_->port(), "GET", job_path() + "?wait_s=20");
  EXPECT_EQ(reply.status, 200);
  EXPECT_EQ(json::parse(reply.body).at("status"), "done");
  EXPECT_LT(seconds_since(start), 2.0);
}

TEST_F(LongPollTest, AClientHangingUpWhileWaitingLeavesNoListenerBehind) {
  {
    testing::HttpConnection conn(server_->port());
    conn.send("GET " + job_path() + "?wait_s=25 HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
    const auto until_registered = Clock::now() + 5s;
    while (events_.listeners() == 0 && Clock::now() < until_registered)
      std::this_thread::sleep_for(5ms);
    ASSERT_EQ(events_.listeners(), 1u);
  }  // closed
  EXPECT_TRUE(listeners_drop_to_zero_within(3s));
  // The server goes on answering, and a later end of the job notifies nobody stale.
  finish_job();
  EXPECT_EQ(testing::http(server_->port(), "GET", job_path()).status, 200);
}

TEST_F(LongPollTest, StopAnswersAWaitingClientAtOnce) {
  auto waiting = std::async(std::launch::async, [&] {
    return testing::http(server_->port(), "GET", job_path() + "?wait_s=25");
  });
  const auto until_registered = Clock::now() + 5s;
  while (events_.listeners() == 0 && Clock::now() < until_registered)
    std::this_thread::sleep_for(5ms);
  ASSERT_EQ(events_.listeners(), 1u);
  const auto start = Clock::now();
  server_->stop();
  EXPECT_LT(seconds_since(start), 5.0);
  ASSERT_EQ(waiting.wait_for(2s), std::future_status::ready);
  const auto reply = waiting.get();
  EXPECT_EQ(reply.status, 200);
  EXPECT_EQ(json::parse(reply.body).at("status"), "queued");
  EXPECT_EQ(events_.listeners(), 0u);
}

}  // namespace
}  // namespace repose::server
