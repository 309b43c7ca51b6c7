#include "server/daemon.hpp"

#include <pthread.h>
#include <signal.h>

#include <boost/asio/ip/address.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>
#include <vector>

#include "api/cross_site.hpp"
#include "api/diagnosis_routes.hpp"
#include "api/job_routes.hpp"
#include "api/model_routes.hpp"
#include "api/preset_routes.hpp"
#include "api/result_routes.hpp"
#include "api/sweep_routes.hpp"
#include "api/system_routes.hpp"
#include "repose/version.hpp"
#include "server/engine_runner.hpp"
#include "server/executor/dispatcher.hpp"
#include "server/executor/local_executor.hpp"
#include "server/executor/slurm_executor.hpp"
#include "server/http_server.hpp"
#include "service/log.hpp"
#include "service/refit/refit_loop.hpp"

namespace repose::server {
namespace {

int cores() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

bool read_token(const std::string& path, std::string* token) {
  std::ifstream in(path);
  if (!in) return false;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto first = text.find_first_not_of(" \t\r\n");
  const auto last = text.find_last_not_of(" \t\r\n");
  *token = first == std::string::npos ? "" : text.substr(first, last - first + 1);
  return true;
}

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// The executor the options name, or nullptr after printing why it cannot be made.
std::unique_ptr<Executor> make_executor(const ServeOptions& o,
                                        const std::filesystem::path& state_dir) {
  if (o.executor == "local") {
    return std::make_unique<LocalExecutor>(
        make_engine_runner(o.threads_per_job, kVersion, (state_dir / "beds").string(),
                           (state_dir / "flows").string()),
        o.workers);
  }
  SlurmConfig c;
  std::error_code ec;
  c.workdir =
      std::filesystem::absolute(
          o.slurm_workdir.empty() ? state_dir / "slurm" : std::filesystem::path(o.slurm_workdir),
          ec)
          .lexically_normal()
          .string();
  c.repose_path = o.slurm_repose_path.empty()
                      ? std::filesystem::read_symlink("/proc/self/exe", ec).string()
                      : o.slurm_repose_path;
  c.partition = o.slurm_partition;
  c.account = o.slurm_account;
  std::string error;
  if (!parse_time_limits(o.slurm_time_limit, &c.time_limits, &error)) {
    std::cerr << "serve: --slurm-time-limit: " << error << "\n";
    return nullptr;
  }
  c.extra_args = split_words(o.slurm_extra_args);
  c.threads_per_job = o.threads_per_job;
  c.max_jobs = o.slurm_max_jobs;
  c.poll_s = o.slurm_poll_s;
  c.engine_version = kVersion;
  return std::make_unique<SlurmExecutor>(std::move(c));
}

}  // namespace

void build_router(api::Router& router, service::App& app, api::Metrics& metrics) {
  api::add_job_routes(router, app);
  api::add_sweep_routes(router, app);
  api::add_result_routes(router, app);
  api::add_model_routes(router, app);
  api::add_diagnosis_routes(router, app);
  api::add_preset_routes(router, app);
  api::add_system_routes(router, app, metrics);  // last: its OpenAPI document lists every route
}

int run_serve(ServeOptions o) {
  boost::system::error_code ec;
  const auto address = boost::asio::ip::make_address(o.host, ec);
  if (ec) {
    std::cerr << "serve: --host '" << o.host << "' is not an IP address\n";
    return 2;
  }
  std::string token;
  if (!o.token_file.empty()) {
    if (!read_token(o.token_file, &token) || token.empty()) {
      std::cerr << "serve: --token-file " << o.token_file << " is missing or empty\n";
      return 2;
    }
  } else if (!address.is_loopback()) {
    std::cerr << "serve: refusing to bind " << o.host
              << " (not loopback) without --token-file: anyone on the network could queue jobs\n";
    return 2;
  }
  std::map<std::string, std::string> bridges;
  try {
    bridges = service::parse_bridges(o.bridges);
  } catch (const std::invalid_argument& e) {
    std::cerr << "serve: --bridge " << e.what() << "\n";
    return 2;
  }
  if (o.threads_per_job <= 0) o.threads_per_job = std::min(cores(), 4);
  if (o.workers <= 0) o.workers = std::max(1, cores() / o.threads_per_job);
  if (o.io_threads <= 0) o.io_threads = std::min(cores(), 4);

  // SIGTERM/SIGINT are taken by sigwait below; every thread started from here inherits the mask.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  try {
    const std::filesystem::path db(o.db_path);
    if (db.has_parent_path()) std::filesystem::create_directories(db.parent_path());
    const std::filesystem::path state_dir =
        db.has_parent_path() ? db.parent_path() : std::filesystem::path(".");
    // The executor first: a configuration it refuses exits before the store is touched.
    std::unique_ptr<Executor> executor = make_executor(o, state_dir);
    if (!executor) return 2;
    storage::Store store(o.db_path);
    // A job's end wakes the long-polls waiting for it (GET /v1/jobs/{id}?wait_s=).
    service::JobEvents job_events;
    store.jobs().set_on_finished([&job_events](std::int64_t) { job_events.notify(); });
    const bool placed_jobs_go_on = o.executor == "slurm";
    const auto recovery =
        store.jobs().recover_interrupted(Dispatcher::kMaxAttempts, placed_jobs_go_on);
    service::log_line(
        "store " + o.db_path + ": schema " + std::to_string(store.schema_version()) + ", " +
        std::to_string(recovery.requeued) + " interrupted jobs queued again, " +
        std::to_string(recovery.failed) + " failed after " +
        std::to_string(Dispatcher::kMaxAttempts) + " interruptions" +
        (placed_jobs_go_on ? ", " + std::to_string(recovery.kept) + " still running in Slurm"
                           : ""));

    service::ModelRegistry models;
    api::Metrics metrics;
    service::RefitLoop refits(store, models, o.min_fit_results,
                              [&metrics] { metrics.add_refit(); });
    refits.set_bridges(bridges);
    Dispatcher jobs(
        store.jobs(), store.snapshots(), std::move(executor),
        [&refits](const storage::ResultRecord& r) { refits.schedule(r.preset); },
        [&metrics](double pss) { metrics.set_particle_steps_per_s(pss); });

    service::App app{store, models, {}, kVersion};
    app.max_job_particle_steps = o.max_job_particle_steps;
    app.workers = o.workers;
    app.hooks.job_queued = [&jobs] { jobs.notify(); };
    app.hooks.cancel_running = [&jobs](std::int64_t id) { jobs.cancel(id); };
    app.hooks.results_landed = [&refits](const std::string& p) { refits.schedule(p); };
    app.hooks.busy_workers = [&jobs] { return jobs.busy(); };
    app.hooks.executor_status = [&jobs] { return jobs.executor_status(); };
    api::Router router;
    build_router(router, app, metrics);
    router.set_token(token);
    // On loopback a state-changing request must name a loopback host: any other Host is a web
    // page whose domain was rebound to this address (api/cross_site.hpp).
    if (address.is_loopback())
      router.set_allowed_hosts(api::loopback_host_names(address.to_string()));
    router.set_error_log([](const std::string& line) { service::log_line(line); });

    HttpServer http(router, metrics, o.log_requests);
    http.set_job_events(&job_events);
    http.start(o.host, o.port, o.io_threads);
    refits.start();
    jobs.start();
    const std::string runs = o.executor == "slurm"
                                 ? "slurm executor: up to " + std::to_string(o.slurm_max_jobs) +
                                       " jobs x " + std::to_string(o.threads_per_job) + " cpus"
                                 : std::to_string(o.workers) + " workers x " +
                                       std::to_string(o.threads_per_job) + " threads";
    service::log_line("listening on http://" + o.host + ":" + std::to_string(http.port()) + " (" +
                      runs + ", " + std::to_string(o.io_threads) + " io threads" +
                      (token.empty() ? "" : ", bearer token required") + ")");

    int received = 0;
    sigwait(&signals, &received);
    service::log_line(std::string("signal ") + (received == SIGTERM ? "SIGTERM" : "SIGINT") +
                      (o.executor == "slurm"
                           ? ": stopping; Slurm jobs go on and are re-attached on the next start"
                           : ": stopping; running jobs go back to the queue"));
    http.stop();
    jobs.stop();
    refits.stop();
    service::log_line("stopped");
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "serve: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace repose::server
