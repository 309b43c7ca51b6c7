// Idempotency keys of the posts that create work (POST /v1/jobs, POST /v1/sweeps): a key, the
// request it first came with (canonical JSON) and the job or sweep it was answered with, so that a
// retry with the same key gets that answer again instead of new work. Kept kIdempotencyKeepHours
// (older keys are forgotten when the next keyed post arrives). Functions of a Connection whose
// lock and transaction the caller holds (the same one that creates the work); not thread-safe by
// themselves.
#pragma once

#include <cstdint>
#include <string>

#include "storage/sqlite.hpp"

namespace repose::storage {

inline constexpr int kIdempotencyKeepHours = 24;

struct IdempotencyKey {
  std::string scope;    // what it creates: "jobs" or "sweeps" (keys of one do not meet the other)
  std::string key;      // the client's Idempotency-Key
  std::string request;  // the request as canonical JSON (equal requests, equal text)
};

enum class KeyMatch {
  kNew,    // not seen in the kept time
  kSame,   // seen with the same request: answer with target_id again
  kOther,  // seen with another request: a client error
};

struct KeyFound {
  KeyMatch match = KeyMatch::kNew;
  std::int64_t target_id = 0;
};

// Forgets the keys older than kIdempotencyKeepHours, then looks `key` up.
KeyFound find_key(Connection& db, const IdempotencyKey& key);
// Remembers a new key as answered with `target_id`.
void remember_key(Connection& db, const IdempotencyKey& key, std::int64_t target_id);

}  // namespace repose::storage
