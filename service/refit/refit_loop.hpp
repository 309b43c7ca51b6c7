// RefitLoop: one background thread that refits the model of a preset after new results of that
// preset land. Requests arriving while a fit is pending or running are coalesced into one more
// fit. Each fit uses only the preset's own results (fidelities never mix) and is published
// (service/refit/publish.hpp): stored as a new model version, then installed in the registry. A preset
// with fewer than min_results results keeps the reference model (version 0); a preset whose model
// was extended by the closed loop keeps its extended form: terms in covariates the results lack
// are carried over with their coefficients (model/extension.hpp), terms in the results' own
// variables (speed, friction) are refitted with the rest.
// A preset bridged from a cheaper one (set_bridges) may answer with the bridge instead
// (model/bridge.hpp): the cheap preset's served fit corrected on this preset's results, from
// kMinBridgeRuns results on, published when no direct fit is possible yet or when it
// cross-validates better on the preset's results than eq. 3 refit to them alone. A new version of
// the cheap preset schedules a refit of the presets bridged from it.
// The rows are read on a reading connection (Results::fit_rows; no write waits for it), the fit
// holds no lock, and only the publication is a (short) write. The loop's thread runs at
// background priority (service/thread_priority.hpp).
// Thread-safe: schedule() may be called from any thread; start() and stop() from the owning
// thread; refit() runs on the loop's thread (or on the caller's, in tests). mutex_ guards dirty_
// and stopping_; the fit itself runs without it.
#pragma once

#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "service/model_registry.hpp"
#include "storage/store.hpp"

namespace repose::service {

// "quick=coarse,..." (faithful=cheap) as a map; empty text: no bridge. Throws
// std::invalid_argument naming the entry when a name is not a preset, a preset is bridged from
// itself, or one is given twice.
std::map<std::string, std::string> parse_bridges(const std::string& text);

class RefitLoop {
 public:
  // on_published is called (on the loop's thread) after each new version is installed.
  RefitLoop(storage::Store& store, ModelRegistry& models, int min_results,
            std::function<void()> on_published = {});
  ~RefitLoop();

  // Faithful preset -> the cheap preset it is bridged from (e.g. quick -> coarse). Call before
  // start().
  void set_bridges(std::map<std::string, std::string> bridges) { bridges_ = std::move(bridges); }

  // Installs the newest stored version of every preset (server start), then starts the thread.
  void start();
  void schedule(const std::string& preset);
  void stop();

  // Fits one preset now on the calling thread; returns false when it has too few results.
  bool refit(const std::string& preset);

 private:
  void run();

  storage::Store& store_;
  ModelRegistry& models_;
  int min_results_;
  std::function<void()> on_published_;
  std::map<std::string, std::string> bridges_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::set<std::string> dirty_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace repose::service
