// Issue 30, item 2: a 100 000-row import must not freeze the API. The server as `repose serve`
// builds it (server::build_router), on one io thread, while another connection to the file holds
// SQLite's write lock, as a long write does: the import waits for the lock, holding the store's
// write lock meanwhile, and health, jobs and predict must still answer at once. Before the fix the
// import ran on the io thread and every read took the write lock, so all three waited for the
// import (7 s in the issue; here until SQLite's 5 s busy timeout). Also run under ThreadSanitizer.
#include <sqlite3.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <string>
#include <thread>

#include "api/result_routes.hpp"
#include "server/http_server.hpp"
#include "server/daemon.hpp"
#include "tests/server/http_client.hpp"
#include "tests/server/store_fixture.hpp"

namespace repose::server {
namespace {

using namespace std::chrono_literals;

// A second connection to the database file, holding its write lock from construction until
// release() (or destruction).
class ForeignWriter {
 public:
  explicit ForeignWriter(const std::string& path) {
    EXPECT_EQ(sqlite3_open(path.c_str(), &db_), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(db_, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr), SQLITE_OK);
  }
  ~ForeignWriter() {
    release();
    sqlite3_close(db_);
  }
  void release() {
    if (holding_) sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr);
    holding_ = false;
  }

 private:
  sqlite3* db_ = nullptr;
  bool holding_ = true;
};

class BigImport : public StoreFixture {
 protected:
  void SetUp() override {
    StoreFixture::SetUp();
    build_router(router_, *context_, metrics_);
    server_.start("127.0.0.1", 0, 1);
  }
  void TearDown() override {
    server_.stop();
    StoreFixture::TearDown();
  }

  // GET target on a new connection: its status, and whether it came within `limit`.
  int answered_within(const std::string& target, std::chrono::milliseconds limit) {
    const auto asked = std::chrono::steady_clock::now();
    testing::HttpConnection c(server_.port());
    const int status = c.request("GET", target).status;
    const auto took = std::chrono::steady_clock::now() - asked;
    EXPECT_LT(took, limit) << "GET " << target << " took "
                           << std::chrono::duration<double>(took).count() << " s";
    return status;
  }

  HttpServer server_{router_, metrics_, false};
};

TEST_F(BigImport, HealthJobsAndPredictAnswerWhileALargestImportWaitsForTheWriteLock) {
  std::string csv = "rpm,mu_s,mu_r,aor_deg\n";
  for (std::int64_t i = 0; i < api::kMaxImportRows; ++i) {
    csv += std::to_string(1 + i % 9) + "," + std::to_string(i % 7) + ",1,3" +
           std::to_string(i % 10) + "\n";
  }
  ASSERT_LT(csv.size(), kMaxBodyBytes);
  ForeignWriter writer((dir_ / "t.db").string());
  testing::HttpReply imported;
  std::thread importer([&] {
    try {  // parsing and storing 100 000 rows under ThreadSanitizer takes well over 30 s
      testing::HttpConnection c(server_.port(), 600);
      imported = c.request("POST", "/v1/results/import?preset=quick&source=big", csv,
                           {{"Content-Type", "text/csv"}});
    } catch (const std::exception& e) {
      imported.body = e.what();
    }
  });
  std::this_thread::sleep_for(300ms);  // the import is read and waits for the lock
  for (int round = 0; round < 3; ++round) {
    EXPECT_EQ(answered_within("/v1/health", 1s), 200);
    EXPECT_EQ(answered_within("/v1/jobs", 1s), 200);
    EXPECT_EQ(answered_within("/v1/predict?mu_s=0.5&mu_r=0.1&rpm=20&preset=quick", 1s), 200);
  }
  EXPECT_EQ(store_->results().count("quick"), 0);  // nothing of the import is visible yet
  writer.release();
  importer.join();
  ASSERT_EQ(imported.status, 200) << imported.body.substr(0, 300);
  EXPECT_EQ(nlohmann::json::parse(imported.body).at("imported"), api::kMaxImportRows);
  EXPECT_EQ(store_->results().count("quick"), api::kMaxImportRows);
}

}  // namespace
}  // namespace repose::server
