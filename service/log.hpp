// One-line log records to stderr with a UTC timestamp: one per request, per job transition and
// per refit. Thread-safe: each line is written with a single write under a lock.
#pragma once

#include <string_view>

namespace repose::service {

void log_line(std::string_view message);

}  // namespace repose::service
