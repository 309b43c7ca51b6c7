// The store's failures, typed by what a caller can do about them: Busy (another writer held the
// lock past the busy timeout; nothing was stored, retry), Full (the disk, or the database's size
// cap, is full; nothing was stored, retry once space is freed), and StorageError for every other
// one (a bug or a broken file). Messages carry SQLite's own text and the statement: for logs,
// never for clients. The HTTP answer to each is api/storage_errors.hpp's. Plain exception types.
#pragma once

#include <stdexcept>
#include <string>

namespace repose::storage {

// Any failure of the store.
class StorageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// SQLITE_BUSY / SQLITE_LOCKED: the database stayed locked past the connection's busy timeout.
class Busy : public StorageError {
 public:
  using StorageError::StorageError;
};

// SQLITE_FULL: the disk or the database's size cap (Database::set_size_limit) is full.
class Full : public StorageError {
 public:
  using StorageError::StorageError;
};

// Throws the type that SQLite's result code `code` (extended or primary) stands for.
[[noreturn]] void throw_storage_error(const std::string& message, int code);

}  // namespace repose::storage
