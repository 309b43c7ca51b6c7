#include "api/metrics.hpp"

#include <atomic>
#include <sstream>

namespace repose::api {
namespace {

// The method label: one of HTTP's registered methods, or "other". A label is kept forever, so
// it must come from a closed set; the request line's method is the client's to choose.
const std::string& method_label(std::string_view method) {
  static const std::string kMethods[] = {"GET",     "HEAD",    "POST",  "PUT",  "DELETE",
                                         "CONNECT", "OPTIONS", "TRACE", "PATCH"};
  static const std::string kOther = "other";
  for (const std::string& m : kMethods)
    if (m == method) return m;
  return kOther;
}

// This thread's shard: threads take the shards in turn as they first record.
std::size_t shard_of_this_thread(std::size_t shards) {
  static std::atomic<std::size_t> next{0};
  thread_local const std::size_t mine = next.fetch_add(1, std::memory_order_relaxed);
  return mine % shards;
}

}  // namespace

void Metrics::record(std::string_view method, std::string_view route, int status,
                     double seconds) {
  Shard& shard = shards_[shard_of_this_thread(kShards)];
  const std::string& label = method_label(method);
  std::lock_guard lock(shard.mutex);
  const auto key = std::tuple<std::string_view, std::string_view, int>(label, route, status);
  if (auto it = shard.requests.find(key); it != shard.requests.end()) {
    ++it->second;
  } else {
    shard.requests.emplace(std::tuple<std::string, std::string, int>(label, route, status), 1);
  }
  for (std::size_t i = 0; i < kLatencyBucketsS.size(); ++i) {
    if (seconds <= kLatencyBucketsS[i]) {
      ++shard.buckets[i];
      break;
    }
  }
  ++shard.latency_count;
  shard.latency_sum_s += seconds;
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
  std::map<std::tuple<std::string, std::string, int>, std::uint64_t> requests;
  std::array<std::uint64_t, kLatencyBucketsS.size()> buckets{};
  std::uint64_t latency_count = 0;
  double latency_sum_s = 0.0;
  for (const Shard& shard : shards_) {
    std::lock_guard lock(shard.mutex);
    for (const auto& [key, n] : shard.requests) requests[key] += n;
    for (std::size_t i = 0; i < buckets.size(); ++i) buckets[i] += shard.buckets[i];
    latency_count += shard.latency_count;
    latency_sum_s += shard.latency_sum_s;
  }
  out << "# HELP repose_http_requests_total HTTP requests by method, route and status.\n"
         "# TYPE repose_http_requests_total counter\n";
  for (const auto& [key, n] : requests) {
    const auto& [method, route, status] = key;
    out << "repose_http_requests_total{method=\"" << method << "\",route=\"" << route
        << "\",status=\"" << status << "\"} " << n << "\n";
  }
  out << "# HELP repose_http_request_duration_seconds Time from parsed request to response.\n"
         "# TYPE repose_http_request_duration_seconds histogram\n";
  std::uint64_t cumulative = 0;
  for (std::size_t i = 0; i < kLatencyBucketsS.size(); ++i) {
    cumulative += buckets[i];
    out << "repose_http_request_duration_seconds_bucket{le=\"" << kLatencyBucketsS[i] << "\"} "
        << cumulative << "\n";
  }
  out << "repose_http_request_duration_seconds_bucket{le=\"+Inf\"} " << latency_count << "\n";
  out << "repose_http_request_duration_seconds_sum " << latency_sum_s << "\n";
  out << "repose_http_request_duration_seconds_count " << latency_count << "\n";
  return out.str();
}

}  // namespace repose::api
