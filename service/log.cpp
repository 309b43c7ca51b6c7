#include "service/log.hpp"

#include <unistd.h>

#include <condition_variable>
#include <ctime>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

namespace repose::service {
namespace {

constexpr std::size_t kBufferBytes = 64 * 1024;

void write_all(const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t w = ::write(STDERR_FILENO, p, left);
    if (w <= 0) break;
    p += w;
    left -= static_cast<std::size_t>(w);
  }
}

// "2026-12-23T21:10:49.123Z " for now; the seconds part is formatted once per second per thread.
void append_stamp(std::string* out) {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  thread_local std::time_t cached_second = -1;
  thread_local char stamp[40];
  thread_local std::size_t stamp_len = 0;
  if (seconds != cached_second) {
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    stamp_len = std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &utc);
    cached_second = seconds;
  }
  out->append(stamp, stamp_len);
  *out += '.';
  *out += static_cast<char>('0' + ms / 100);
  *out += static_cast<char>('0' + (ms / 10) % 10);
  *out += static_cast<char>('0' + ms % 10);
  *out += "Z ";
}

// The buffer of request lines and its writer thread (started with the first request line). The
// destructor, at the end of the process, writes what is left. mutex_ guards buffer_ and
// stopping_; write_mutex_ orders the writes (taken before mutex_ is released, so a line handed
// over later is never written first).
class Sink {
 public:
  static Sink& instance() {
    static Sink sink;
    return sink;
  }
  ~Sink() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    if (writer_.joinable()) writer_.join();
    write_waiting(std::unique_lock(mutex_));
  }
  void now(const std::string& line) {
    std::unique_lock lock(mutex_);
    buffer_ += line;
    write_waiting(std::move(lock));
  }
  void later(const std::string& line) {
    std::unique_lock lock(mutex_);
    buffer_ += line;
    if (!writer_.joinable() && !stopping_) writer_ = std::thread([this] { run(); });
    if (buffer_.size() >= kBufferBytes) write_waiting(std::move(lock));
  }

 private:
  Sink() = default;
  // Takes the waiting lines and writes them, releasing `lock` once the write order is held.
  void write_waiting(std::unique_lock<std::mutex> lock) {
    if (buffer_.empty()) return;
    std::string out = std::exchange(buffer_, std::string());
    std::lock_guard order(write_mutex_);
    lock.unlock();
    write_all(out);
  }
  void run() {
    std::unique_lock lock(mutex_);
    while (!stopping_) {
      wake_.wait_for(lock, kRequestLogDelay);
      write_waiting(std::move(lock));
      lock = std::unique_lock(mutex_);
    }
  }

  std::mutex mutex_;
  std::mutex write_mutex_;
  std::condition_variable wake_;
  std::string buffer_;
  bool stopping_ = false;
  std::thread writer_;
};

std::string stamped(std::string_view message) {
  std::string line;
  line.reserve(message.size() + 32);
  append_stamp(&line);
  line += message;
  line += '\n';
  return line;
}

}  // namespace

void log_line(std::string_view message) {
  Sink::instance().now(stamped(message));
}

void log_request_line(std::string_view message) {
  Sink::instance().later(stamped(message));
}

}  // namespace repose::service
