// The log line and the metrics of each answer of a Session (http_session.hpp); the rest of the
// request path is in http_session.cpp.
#include <charconv>
#include <chrono>
#include <cstring>

#include "server/http_session.hpp"
#include "service/log.hpp"

namespace repose::server::http_detail {

void Session::record(int status, std::size_t body_bytes, std::string_view pattern,
                     const char* note) {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  shared_.metrics.record(method_, pattern, status, seconds);
  if (shared_.log_requests) {
    // "http GET /v1/jobs/1 200 812B 0.410ms": to_chars, not printf (the request hot path).
    std::string line;
    line.reserve(48 + method_.size() + target_.size() + std::strlen(note));
    line.append("http ").append(method_).append(" ").append(target_).append(" ");
    char number[32];
    const auto put = [&](auto... value) {
      const auto [end, ec] = std::to_chars(number, number + sizeof number, value...);
      line.append(number, ec == std::errc() ? end : number);
    };
    put(status);
    line += ' ';
    put(body_bytes);
    line += "B ";
    put(seconds * 1e3, std::chars_format::fixed, 3);
    line.append("ms").append(note);
    service::log_request_line(line);
  }
}

}  // namespace repose::server::http_detail
