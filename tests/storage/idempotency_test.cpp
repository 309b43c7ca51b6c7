// Idempotency keys in the store: a key answers with the work it first created, in the same
// transaction as that work (so a key never names work that was not stored), is refused with
// another request, and is forgotten after kIdempotencyKeepHours.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <string>

#include "storage/store.hpp"

namespace repose::storage {
namespace {

class IdempotencyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() /
            ("repose_idem_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".db");
    std::filesystem::remove(path_);
  }
  void TearDown() override {
    for (const char* suffix : {"", "-wal", "-shm"})
      std::filesystem::remove(path_.string() + suffix);
  }
  static NewJob job(const std::string& hash) { return {"{}", "{}", hash, "tiny"}; }
  // Ages every stored key by `hours`, as if it had been stored that long ago.
  void age_keys(int hours) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
    const std::string sql =
        "UPDATE idempotency_keys SET created_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now', '-" +
        std::to_string(hours) + " hours')";
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
  }
  std::filesystem::path path_;
};

TEST_F(IdempotencyTest, AKeyAnswersItsFirstJobUntilItExpires) {
  const IdempotencyKey key{"jobs", "abc", R"({"preset":"tiny"})"};
  std::int64_t first = 0;
  {
    Store store(path_.string());
    const auto a = store.jobs().insert(job("h"), true, &key);
    EXPECT_TRUE(a.created);
    EXPECT_EQ(a.key, KeyMatch::kNew);
    first = a.job.id;
    const auto b = store.jobs().insert(job("h"), true, &key);  // force, yet the same job
    EXPECT_EQ(b.key, KeyMatch::kSame);
    EXPECT_FALSE(b.created);
    EXPECT_EQ(b.job.id, first);
    const IdempotencyKey other{"jobs", "abc", R"({"preset":"quick"})"};
    const auto c = store.jobs().insert(job("h2"), true, &other);
    EXPECT_EQ(c.key, KeyMatch::kOther);
    EXPECT_EQ(store.jobs().count({}), 1);
  }
  age_keys(kIdempotencyKeepHours - 1);
  {
    Store store(path_.string());  // a restart: the key is in the file
    EXPECT_EQ(store.jobs().insert(job("h"), true, &key).job.id, first);
  }
  age_keys(kIdempotencyKeepHours + 1);
  {
    Store store(path_.string());
    const auto late = store.jobs().insert(job("h"), true, &key);
    EXPECT_EQ(late.key, KeyMatch::kNew);  // forgotten: new work
    EXPECT_TRUE(late.created);
    EXPECT_NE(late.job.id, first);
  }
}

TEST_F(IdempotencyTest, ALabelIsStoredWithItsJobAndFiltersTheCount) {
  Store store(path_.string());
  NewJob labelled = job("a");
  labelled.label = "campaign-1";
  const auto a = store.jobs().insert(labelled, false);
  store.jobs().insert(job("b"), false);
  EXPECT_EQ(store.jobs().get(a.job.id)->label, "campaign-1");
  JobQuery by_label;
  by_label.label = "campaign-1";
  EXPECT_EQ(store.jobs().count(by_label), 1);
  EXPECT_EQ(store.jobs().list(by_label).size(), 1u);
  EXPECT_EQ(store.jobs().count({}), 2);
  EXPECT_EQ(store.schema_version(), 8);
}

}  // namespace
}  // namespace repose::storage
