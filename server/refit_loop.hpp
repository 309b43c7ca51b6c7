// RefitLoop: one background thread that refits the model of a preset after new results of that
// preset land. Requests arriving while a fit is pending or running are coalesced into one more
// fit. Each fit uses only the preset's own results (fidelities never mix), is stored as a new
// model version and then installed in the registry, which predictions read atomically. A preset
// with fewer than min_results results keeps the reference model (version 0); a preset whose model
// was extended with covariate terms (closed loop) keeps that model.
// Thread-safe: schedule() may be called from any thread.
#pragma once

#include <condition_variable>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "api/metrics.hpp"
#include "api/model_registry.hpp"
#include "storage/store.hpp"

namespace repose::server {

class RefitLoop {
 public:
  RefitLoop(storage::Store& store, api::ModelRegistry& models, api::Metrics& metrics,
            int min_results);
  ~RefitLoop();

  // Installs the newest stored version of every preset (server start), then starts the thread.
  void start();
  void schedule(const std::string& preset);
  void stop();

  // Fits one preset now on the calling thread; returns false when it has too few results.
  bool refit(const std::string& preset);

 private:
  void run();

  storage::Store& store_;
  api::ModelRegistry& models_;
  api::Metrics& metrics_;
  int min_results_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::set<std::string> dirty_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace repose::server
