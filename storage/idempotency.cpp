#include "storage/idempotency.hpp"

#include "storage/database.hpp"

namespace repose::storage {

KeyFound find_key(Connection& db, const IdempotencyKey& key) {
  {
    Statement forget(db.handle(),
                     "DELETE FROM idempotency_keys WHERE created_at < "
                     "strftime('%Y-%m-%dT%H:%M:%fZ', 'now', ?1)");
    forget.bind(1, "-" + std::to_string(kIdempotencyKeepHours) + " hours");
    forget.run();
  }
  Statement q(db.handle(),
              "SELECT request, target_id FROM idempotency_keys WHERE scope = ?1 AND key = ?2");
  q.bind(1, key.scope).bind(2, key.key);
  if (!q.step()) return {};
  return {q.column_text(0) == key.request ? KeyMatch::kSame : KeyMatch::kOther, q.column_int(1)};
}

void remember_key(Connection& db, const IdempotencyKey& key, std::int64_t target_id) {
  Statement q(db.handle(),
              sql_now("INSERT INTO idempotency_keys (scope, key, request, target_id, created_at) "
                      "VALUES (?1, ?2, ?3, ?4, $NOW)"));
  q.bind(1, key.scope).bind(2, key.key).bind(3, key.request).bind(4, target_id);
  q.run();
}

}  // namespace repose::storage
