// The fixture of the tests against the real `repose serve` binary (serve_test.cpp,
// serve_routes_test.cpp): a process on 127.0.0.1 with a free port and a SQLite file in a
// temporary folder, spoken to over real HTTP, and the short tiny jobs they post.
#pragma once

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "http_client.hpp"
#include "server_process.hpp"

namespace repose::testing {

using namespace std::chrono_literals;
using nlohmann::json;

class ServeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("repose_serve_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    server_.reset();
    if (!HasFailure()) std::filesystem::remove_all(dir_);
  }

  ServerProcess& start(std::vector<std::string> args = {"--workers", "1", "--threads-per-job",
                                                        "1"}) {
    server_ = std::make_unique<ServerProcess>(dir_, std::move(args));
    server_->start();
    return *server_;
  }

  HttpReply call(const std::string& method, const std::string& target, const std::string& body = {},
                 const std::map<std::string, std::string>& headers = {}) {
    return http(server_->port(), method, target, body, headers);
  }
  json get_json(const std::string& target) {
    const auto r = call("GET", target);
    EXPECT_EQ(r.status, 200) << target << ": " << r.body;
    return json::parse(r.body);
  }

  // Polls the job until `stop(job)` holds, up to `timeout`; returns its last state.
  template <class Stop>
  json poll_job(std::int64_t id, Stop stop, std::chrono::seconds timeout = 120s) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    json job;
    while (std::chrono::steady_clock::now() < deadline) {
      job = get_json("/v1/jobs/" + std::to_string(id));
      if (stop(job)) return job;
      std::this_thread::sleep_for(20ms);
    }
    return job;
  }

  // Polls the job until its status is `want` (or any final state), up to `timeout`.
  json wait_job(std::int64_t id, const std::string& want, std::chrono::seconds timeout = 120s) {
    return poll_job(
        id,
        [&want](const json& job) {
          const std::string s = job.at("status");
          return s == want ||
                 (want != "running" && (s == "done" || s == "failed" || s == "cancelled"));
        },
        timeout);
  }

  std::int64_t count_rows(const std::string& sql) {
    sqlite3* db = nullptr;
    sqlite3_open_v2((dir_ / "repose.db").c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* stmt = nullptr;
    sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr);
    std::int64_t n = -1;
    if (sqlite3_step(stmt) == SQLITE_ROW) n = sqlite3_column_int64(stmt, 0);
    sqlite3_finalize(stmt);
    sqlite3_close(db);
    return n;
  }

  // The tiny preset, shortened further (settle at most 0.1 s, rotate at most 0.5 s) so that a job
  // takes seconds on a CI core.
  static json short_tiny(double mu_s, double mu_r, double rpm) {
    return {{"preset", "tiny"},    {"mu_s", mu_s},           {"mu_r", mu_r},         {"rpm", rpm},
            {"settle_max_s", 0.1}, {"steady_window_s", 0.2}, {"max_duration_s", 0.5}};
  }
  // A job that is still running when a test acts on it: at least 2.5 s of rotation (a steady
  // window that long), about 1.4 s of one fast core (the 0.5 s job above can end within 0.3 s).
  static json long_tiny(double mu_s, double mu_r, double rpm) {
    json spec = short_tiny(mu_s, mu_r, rpm);
    spec["steady_window_s"] = 2.5;
    spec["max_duration_s"] = 3.0;
    return spec;
  }
  static std::string tiny_job(double mu_s = 0.5, double mu_r = 0.1, double rpm = 20) {
    return short_tiny(mu_s, mu_r, rpm).dump();
  }

  std::filesystem::path dir_;
  std::unique_ptr<ServerProcess> server_;
};

}  // namespace repose::testing
