// Metrics: request counts per route and status, a request-latency histogram, and engine
// throughput, rendered as Prometheus text together with the store's job counts.
// Thread-safe: record() is called by every server thread. Each thread counts into its own shard
// (its own lock, never contended by the other io threads; the key is looked up without
// allocating), and render() adds the shards up, so recording costs no shared lock on a request's
// path.
#pragma once

#include <array>
#include <atomic>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <tuple>

#include "service/app.hpp"  // the store whose job counts it renders
#include "service/executor_status.hpp"

namespace repose::api {

class Metrics {
 public:
  static constexpr std::array<double, 12> kLatencyBucketsS = {
      0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.5, 2.5};

  // Counts one answered request. `route` is the matched pattern (a closed set); a method that is
  // not one of HTTP's registered methods is counted as "other", so no label grows without bound.
  void record(std::string_view method, std::string_view route, int status, double seconds);
  void set_particle_steps_per_s(double value) { particle_steps_per_s_.store(value); }
  void add_refit() { refits_.fetch_add(1); }

  // Prometheus text exposition format 0.0.4.
  std::string render(storage::Store& store, std::size_t running_workers,
                     const service::ExecutorStatus* executor = nullptr) const;

 private:
  // Orders the (method, route, status) keys, and finds a stored key from string views without
  // building strings: tuples of strings and of views do not compare with each other.
  struct RequestKeyLess {
    using is_transparent = void;
    template <class A, class B>
    bool operator()(const A& a, const B& b) const {
      return view(a) < view(b);
    }
    template <class K>
    static std::tuple<std::string_view, std::string_view, int> view(const K& k) {
      return {std::get<0>(k), std::get<1>(k), std::get<2>(k)};
    }
  };
  // One thread's counts (threads share a shard only past kShards threads).
  struct alignas(64) Shard {
    mutable std::mutex mutex;
    std::map<std::tuple<std::string, std::string, int>, std::uint64_t, RequestKeyLess> requests;
    std::array<std::uint64_t, kLatencyBucketsS.size()> buckets{};
    std::uint64_t latency_count = 0;
    double latency_sum_s = 0.0;
  };
  static constexpr std::size_t kShards = 8;
  std::array<Shard, kShards> shards_;
  std::atomic<double> particle_steps_per_s_{0.0};
  std::atomic<std::uint64_t> refits_{0};
};

}  // namespace repose::api
