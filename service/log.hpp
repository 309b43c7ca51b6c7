// One-line log records to stderr with a UTC timestamp: one per request, per job transition and
// per refit. log_line() writes at once (a job's transitions, refits, startup and shutdown lines).
// log_request_line() is the HTTP hot path: its lines go to a buffer that a background thread
// writes out within kRequestLogDelay (or once 64 KiB wait), so a request costs no write system
// call of its own. Every log_line() and the end of the process write the waiting lines first:
// lines keep their order. Thread-safe.
#pragma once

#include <chrono>
#include <string_view>

namespace repose::service {

inline constexpr std::chrono::milliseconds kRequestLogDelay{50};

void log_line(std::string_view message);
void log_request_line(std::string_view message);

}  // namespace repose::service
