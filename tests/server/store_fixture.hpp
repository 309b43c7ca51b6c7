// What the dispatcher, executor and refit loop tests share: a temporary store (that of the route
// tests' fixture) with helpers, and the result a test run ends with.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <thread>

#include "storage/store.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::server {

// The result a test run of `job` ends with: AoR 30 + its id.
inline storage::ResultRecord test_result(const storage::JobRecord& job) {
  storage::ResultRecord r;
  r.preset = job.preset;
  r.aor_mean_deg = 30.0 + static_cast<double>(job.id);
  r.engine_version = "test";
  r.contact_law = "test";
  return r;
}

// The route tests' temporary store (store_) with helpers to queue a job and wait for a condition.
class StoreFixture : public api::ServiceFixture {
 protected:
  std::int64_t queue(const std::string& hash) {
    return store_->jobs().insert({"{}", "{}", hash, "tiny"}, false).job.id;
  }

  template <class Pred>
  bool wait_for(Pred pred, std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (pred()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return pred();
  }
};

}  // namespace repose::server
