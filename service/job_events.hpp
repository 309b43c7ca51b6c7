// JobEvents: tells whoever listens that a job has ended (done, failed or cancelled), so that a
// long-poll (GET /v1/jobs/{id}?wait_s=) answers at once instead of polling the store. The daemon
// connects it to the job queue (storage::JobQueue::set_on_finished); the HTTP server's waiting
// sessions listen. Thread-safe: listen, forget and notify from any thread; listeners are called
// on the notifying thread, outside the lock, and must only post work elsewhere.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>

namespace repose::service {

class JobEvents {
 public:
  using Listener = std::function<void()>;
  // Registers `listener` until forget(the returned id).
  std::uint64_t listen(Listener listener);
  void forget(std::uint64_t id);
  // Calls every listener registered now.
  void notify();
  std::size_t listeners() const;

 private:
  mutable std::mutex mutex_;
  std::uint64_t next_ = 1;
  std::map<std::uint64_t, Listener> listeners_;
};

}  // namespace repose::service
