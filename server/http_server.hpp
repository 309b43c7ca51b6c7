// HttpServer: the Beast/Asio HTTP/1.1 listener and its per-connection sessions. Each session
// reads one request at a time (keep-alive), hands it to the Router as a plain api::Request, writes
// the response, logs one line and records metrics. Bodies over kMaxBodyBytes get 413, malformed
// HTTP 400 (then the connection closes). Routes marked long_running (a diagnosis: seconds of
// CPU; a results import: a long write) are answered on a pool of compute threads at background
// priority, so io threads only parse, route and write, and get a core first. Their
// api::Request::stop is requested when the client closes its connection (a half-close counts) or
// the server stops, and work whose client left before it started never runs. A long-poll (a
// handler's api::Response::wait_until) holds no thread: it is asked again when `job_events`
// says a job ended, at its deadline, or when the server stops.
// Runs its own io and compute threads; start() and stop() from one controlling thread.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "api/metrics.hpp"
#include "api/router.hpp"
#include "service/job_events.hpp"

namespace repose::server {

inline constexpr std::size_t kMaxBodyBytes = 1 << 20;  // 1 MiB

class HttpServer {
 public:
  HttpServer(const api::Router& router, api::Metrics& metrics, bool log_requests = true);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Binds host:port (port 0: any free port) and starts `threads` io threads (running one
  // io_context, each connection on its own strand) and as many compute threads. Also tells
  // glibc, process-wide, to keep freed blocks of up to 64 MiB for reuse (large answers are not
  // faulted in anew each time). Throws on failure.
  void start(const std::string& host, std::uint16_t port, int threads);
  std::uint16_t port() const;
  // Where waiting long-polls hear that a job ended (before start(); it must outlive the server).
  void set_job_events(service::JobEvents* events);
  // Stops accepting, closes idle connections, stops long-running work (running: 503 cancelled
  // within one fit; queued: answered so without starting), waits (up to 10 s) until every request
  // being answered has had its answer written, then stops the io context and joins its threads.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace repose::server
