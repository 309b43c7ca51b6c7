#include "service/job_events.hpp"

#include <vector>

namespace repose::service {

std::uint64_t JobEvents::listen(Listener listener) {
  std::lock_guard lock(mutex_);
  const std::uint64_t id = next_++;
  listeners_.emplace(id, std::move(listener));
  return id;
}

void JobEvents::forget(std::uint64_t id) {
  std::lock_guard lock(mutex_);
  listeners_.erase(id);
}

void JobEvents::notify() {
  std::vector<Listener> now;
  {
    std::lock_guard lock(mutex_);
    now.reserve(listeners_.size());
    for (const auto& [id, listener] : listeners_) now.push_back(listener);
  }
  for (const Listener& listener : now) listener();
}

std::size_t JobEvents::listeners() const {
  std::lock_guard lock(mutex_);
  return listeners_.size();
}

}  // namespace repose::service
