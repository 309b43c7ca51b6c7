#include "api/metrics.hpp"

#include <sstream>

namespace repose::api {
namespace {

// The method label: one of HTTP's registered methods, or "other". A label is kept forever, so
// it must come from a closed set; the request line's method is the client's to choose.
const std::string& method_label(const std::string& method) {
  static const std::string kMethods[] = {"GET",     "HEAD",    "POST",  "PUT",  "DELETE",
                                         "CONNECT", "OPTIONS", "TRACE", "PATCH"};
  static const std::string kOther = "other";
  for (const std::string& m : kMethods)
    if (m == method) return m;
  return kOther;
}

}  // namespace

void Metrics::record(const std::string& method, const std::string& route, int status,
                     double seconds) {
  std::lock_guard lock(mutex_);
  ++requests_[{method_label(method), route, status}];
  for (std::size_t i = 0; i < kLatencyBucketsS.size(); ++i) {
    if (seconds <= kLatencyBucketsS[i]) {
      ++buckets_[i];
      break;
    }
  }
  ++latency_count_;
  latency_sum_s_ += seconds;
}

std::string Metrics::render(storage::Store& store, std::size_t running_workers,
                            const service::ExecutorStatus* executor) const {
  std::ostringstream out;
  const auto counts = store.jobs().count_by_status();
  out << "# HELP repose_jobs Jobs in the store by status.\n# TYPE repose_jobs gauge\n";
  for (const auto& [status, n] : counts) {
    out << "repose_jobs{status=\"" << names::name_of(status) << "\"} " << n << "\n";
  }
  out << "# HELP repose_queue_depth Jobs waiting for a worker.\n# TYPE repose_queue_depth gauge\n";
  out << "repose_queue_depth " << counts.at(storage::JobStatus::kQueued) << "\n";
  out << "# HELP repose_workers_busy Workers running a job now.\n"
         "# TYPE repose_workers_busy gauge\n";
  out << "repose_workers_busy " << running_workers << "\n";
  if (executor) {
    const std::string kind = "{executor=\"" + executor->kind + "\"}";
    out << "# HELP repose_executor_jobs_submitted_total Jobs handed to the executor since start "
           "(slurm: sbatch submissions).\n# TYPE repose_executor_jobs_submitted_total counter\n"
        << "repose_executor_jobs_submitted_total" << kind << " " << executor->submitted << "\n"
        << "# HELP repose_executor_jobs_running The executor's jobs running now.\n"
           "# TYPE repose_executor_jobs_running gauge\n"
        << "repose_executor_jobs_running" << kind << " " << executor->running << "\n"
        << "# HELP repose_executor_jobs_pending The executor's jobs waiting for resources "
           "(slurm: PENDING).\n# TYPE repose_executor_jobs_pending gauge\n"
        << "repose_executor_jobs_pending" << kind << " " << executor->pending << "\n";
  }
  out << "# HELP repose_engine_particle_steps_per_second Latest engine throughput reported by a "
         "running job.\n# TYPE repose_engine_particle_steps_per_second gauge\n";
  out << "repose_engine_particle_steps_per_second " << particle_steps_per_s_.load() << "\n";
  out << "# HELP repose_refits_total Model refits completed.\n# TYPE repose_refits_total counter\n";
  out << "repose_refits_total " << refits_.load() << "\n";
  std::lock_guard lock(mutex_);
  out << "# HELP repose_http_requests_total HTTP requests by method, route and status.\n"
         "# TYPE repose_http_requests_total counter\n";
  for (const auto& [key, n] : requests_) {
    const auto& [method, route, status] = key;
    out << "repose_http_requests_total{method=\"" << method << "\",route=\"" << route
        << "\",status=\"" << status << "\"} " << n << "\n";
  }
  out << "# HELP repose_http_request_duration_seconds Time from parsed request to response.\n"
         "# TYPE repose_http_request_duration_seconds histogram\n";
  std::uint64_t cumulative = 0;
  for (std::size_t i = 0; i < kLatencyBucketsS.size(); ++i) {
    cumulative += buckets_[i];
    out << "repose_http_request_duration_seconds_bucket{le=\"" << kLatencyBucketsS[i] << "\"} "
        << cumulative << "\n";
  }
  out << "repose_http_request_duration_seconds_bucket{le=\"+Inf\"} " << latency_count_ << "\n";
  out << "repose_http_request_duration_seconds_sum " << latency_sum_s_ << "\n";
  out << "repose_http_request_duration_seconds_count " << latency_count_ << "\n";
  return out.str();
}

}  // namespace repose::api
