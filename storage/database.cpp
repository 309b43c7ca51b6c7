#include "storage/database.hpp"

#include <algorithm>

#include "storage/schema.hpp"

namespace repose::storage {

Database::Database(const std::string& path)
    : path_(path), db_(std::make_unique<Connection>(path)) {
  db_->exec("PRAGMA journal_mode=WAL");
  db_->exec("PRAGMA synchronous=FULL");
  db_->exec("PRAGMA foreign_keys=ON");
  schema_version_ = migrate(*db_);
  for (int i = 0; i < kReaders; ++i) {
    readers_.push_back(std::make_unique<Connection>(path));
    readers_.back()->exec("PRAGMA query_only=ON");
    idle_.push_back(readers_.back().get());
  }
}

Database::Lease::Lease(Database& database) : db(database) {
  std::unique_lock lock(db.readers_mutex_);
  db.reader_free_.wait(lock, [&] { return !db.idle_.empty(); });
  connection = db.idle_.back();
  db.idle_.pop_back();
}

Database::Lease::~Lease() {
  {
    std::lock_guard lock(db.readers_mutex_);
    db.idle_.push_back(connection);
  }
  db.reader_free_.notify_one();
}

void Database::set_size_limit(std::int64_t bytes) {
  std::lock_guard lock(mutex_);
  std::int64_t page_size = 4096;
  {
    Statement q(db_->handle(), "PRAGMA page_size");
    if (q.step()) page_size = q.column_int(0);
  }
  // SQLite's default (and largest) cap stands for "no limit".
  const std::int64_t pages = bytes > 0 ? std::max<std::int64_t>(1, bytes / page_size) : 4294967294;
  db_->exec("PRAGMA max_page_count=" + std::to_string(pages));
}

std::string sql_now(std::string_view sql) {
  constexpr std::string_view kKey = "$NOW";
  constexpr std::string_view kNow = "strftime('%Y-%m-%dT%H:%M:%fZ','now')";
  std::string out;
  for (auto at = sql.find(kKey); at != std::string_view::npos; at = sql.find(kKey)) {
    out.append(sql.substr(0, at)).append(kNow);
    sql.remove_prefix(at + kKey.size());
  }
  return out.append(sql);
}

std::string ids_to_json(const std::vector<std::int64_t>& ids) {
  std::string out = "[";
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (i) out += ',';
    out += std::to_string(ids[i]);
  }
  return out + ']';
}

std::vector<std::int64_t> ids_from_json(const std::string& text) {
  std::vector<std::int64_t> ids;
  std::string number;
  for (char c : text) {
    if ((c >= '0' && c <= '9') || c == '-') {
      number += c;
    } else if (!number.empty()) {
      ids.push_back(std::stoll(number));
      number.clear();
    }
  }
  if (!number.empty()) ids.push_back(std::stoll(number));
  return ids;
}

}  // namespace repose::storage
