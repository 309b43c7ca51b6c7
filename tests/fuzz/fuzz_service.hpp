// What the fuzz targets that go through the router share: the service as `repose serve` builds
// it (server/daemon.cpp run_serve), without sockets, workers or refits. A real storage::Store on
// a SQLite file in a private scratch directory ($REPOSE_FUZZ_TMPDIR, else /dev/shm when it exists,
// so a commit costs no fsync, else the system temp directory), the model registry, the metrics,
// and every route of server::build_router with empty hooks: a queued job is never run.
//
// The service (store, registry, metrics, router) is rebuilt from an empty file every
// REPOSE_FUZZ_INPUTS_PER_STORE inputs (default 64): building it costs ~5 ms, most of it the
// registry's reference model, which would cap the router targets near 100 inputs/s. So an input
// may see what the previous inputs of its batch stored. A saved crash input replayed on its own
// (one process per file, as tests/fuzz/run_fuzzers.sh does) always starts from an empty store;
// what one request stores, a later request of the same input sees, so stateful defects are
// still found and replayed in one input. REPOSE_FUZZ_INPUTS_PER_STORE=1: a fresh service for
// every input (fully deterministic, slower).
//
// Checks every answer the way a client relies on it: never 500 (an internal error is a defect
// here too), a JSON body whenever the content type says JSON, and a Beast response that
// serialises as Session::send writes it. A failed check prints the request and the answer (and
// the router's error log line) and aborts, which libFuzzer reports as a crash.
#pragma once

#include <boost/beast/http.hpp>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

#include "api/cross_site.hpp"
#include "api/http_types.hpp"
#include "api/metrics.hpp"
#include "service/model_registry.hpp"
#include "api/router.hpp"
#include "service/app.hpp"
#include "server/daemon.hpp"
#include "storage/store.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace repose::fuzz {

inline std::filesystem::path scratch_root() {
  if (const char* dir = std::getenv("REPOSE_FUZZ_TMPDIR"); dir && *dir) return dir;
  std::error_code ec;
  if (std::filesystem::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0)
    return "/dev/shm";
  return std::filesystem::temp_directory_path();
}

// The members in the order run_serve builds them; the router (last) goes first, closing the
// measurement store its diagnosis routes hold before the main store closes.
struct Service {
  explicit Service(const std::string& db_path)
      : store(db_path), app{store, models, {}, "fuzz"} {
    server::build_router(router, app, metrics);
    router.set_allowed_hosts(api::loopback_host_names("127.0.0.1"));  // as serve on loopback
    router.set_error_log([this](const std::string& line) { last_error = line; });
  }
  storage::Store store;
  service::ModelRegistry models;
  api::Metrics metrics;
  service::App app;
  api::Router router;
  std::string last_error;  // the router's last internal-error log line
};

class Fixture {
 public:
  Fixture() {
    remove_stale(scratch_root());
    dir_ = scratch_root() / ("repose-fuzz-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    if (const char* n = std::getenv("REPOSE_FUZZ_INPUTS_PER_STORE"); n && std::atol(n) > 0)
      inputs_per_store_ = std::atol(n);
  }
  ~Fixture() {
    service_.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  // The service for the next input (a fresh one every inputs_per_store_ inputs).
  Service& next_input() {
    if (!service_ || ++inputs_ >= inputs_per_store_) {
      inputs_ = 0;
      service_.reset();
      std::error_code ec;
      for (const char* suffix : {"", "-wal", "-shm", "-journal"})
        std::filesystem::remove(dir_ / (db_name() + suffix), ec);
      ++generation_;
      service_ = std::make_unique<Service>((dir_ / db_name()).string());
    }
    return *service_;
  }

 private:
  // A crash aborts before exit handlers run: drop the directories of fuzzers that are gone.
  static void remove_stale(const std::filesystem::path& root) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(root, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("repose-fuzz-", 0) != 0) continue;
      const std::string pid = name.substr(12);
      if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
      if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH)
        std::filesystem::remove_all(entry.path(), ec);
    }
  }

  std::string db_name() const { return "store-" + std::to_string(generation_) + ".db"; }

  std::filesystem::path dir_;
  std::unique_ptr<Service> service_;
  long inputs_per_store_ = 64;
  long inputs_ = 0;
  long generation_ = 0;
};

// One per process; destroyed at exit (libFuzzer exits normally after -max_total_time/-runs).
inline Fixture& fixture() {
  static Fixture f;
  return f;
}

inline std::string describe(const api::Request& request) {
  return request.method + " " + excerpt(request.path) + " (" +
         std::to_string(request.query.size()) + " query params, content-type '" +
         excerpt(request.content_type, 80) + "', body " + excerpt(request.body, 300) + ")";
}

// The answer as Session::send turns it into a Beast message, serialised as it is written.
inline void check_serialises(const api::Response& response, unsigned version, bool keep_alive) {
  namespace http = boost::beast::http;
  http::response<http::string_body> res;
  res.version(version);
  res.result(static_cast<unsigned>(response.status));
  res.set(http::field::server, "repose");
  res.set(http::field::content_type, response.content_type);
  res.keep_alive(keep_alive);
  res.body() = response.body;
  res.prepare_payload();
  std::ostringstream out;
  out << res;
  if (!out) fail("the response did not serialise");
}

// REPOSE_FUZZ_VERBOSE=1 prints every request and its status (to see what a corpus exercises).
inline bool verbose() {
  static const bool on = std::getenv("REPOSE_FUZZ_VERBOSE") != nullptr;
  return on;
}

inline void check_response(const Service& service, const std::string& request,
                           const api::Response& response) {
  if (verbose())
    std::fprintf(stderr, "%s -> %d %s\n", request.c_str(), response.status,
                 excerpt(response.body, 160).c_str());
  const std::string where = "request " + request + " -> " + std::to_string(response.status) +
                            " " + excerpt(response.content_type, 80) + " " +
                            excerpt(response.body, 400);
  if (response.status == 500)
    fail("500 answered: " + where + "; error log: " + excerpt(service.last_error, 2000));
  if (response.status < 100 || response.status > 599) fail("status out of range: " + where);
  if (response.content_type.rfind("application/json", 0) == 0 &&
      !nlohmann::json::accept(response.body))
    fail("the body is not JSON: " + where);
}

}  // namespace repose::fuzz
