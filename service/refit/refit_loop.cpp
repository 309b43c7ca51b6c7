#include "service/refit/refit_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "engine/drum/spec.hpp"
#include "model/extension.hpp"
#include "model/fill_error.hpp"
#include "service/log.hpp"
#include "service/refit/publish.hpp"
#include "service/thread_priority.hpp"

namespace repose::service {
namespace {

// Results arriving within this window after the first are fitted together.
constexpr auto kCoalesceWindow = std::chrono::milliseconds(250);

// Why a fit must not answer predictions (empty when it may): a model with non-finite numbers
// would answer NaN, and a fit with no degrees of freedom left has no error estimate.
std::string unusable(const model::Model& m) {
  if (m.stats.dof <= 0) return "no degrees of freedom: more results needed";
  if (!std::isfinite(m.stats.chi2_dof)) return "chi2/dof is not finite";
  if (!m.params.allFinite() || !m.covariance.allFinite()) return "non-finite coefficients";
  return {};
}

}  // namespace

RefitLoop::RefitLoop(storage::Store& store, ModelRegistry& models, int min_results,
                     std::function<void()> on_published)
    : store_(store),
      models_(models),
      min_results_(std::max(1, min_results)),
      on_published_(std::move(on_published)) {}

RefitLoop::~RefitLoop() {
  stop();
}

void RefitLoop::start() {
  for (const auto& preset : engine::preset_names()) {
    try {
      if (auto v = store_.model_versions().latest(preset)) {
        models_.install(active_from_record(*v));
        log_line("model: " + preset + " answers with stored version " + std::to_string(v->id));
      }
    } catch (const std::exception& e) {
      log_line("model: stored version of " + preset + " unreadable: " + e.what());
    }
  }
  thread_ = std::thread([this] { run(); });
}

void RefitLoop::schedule(const std::string& preset) {
  {
    std::lock_guard lock(mutex_);
    dirty_.insert(preset);
  }
  wake_.notify_all();
}

void RefitLoop::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void RefitLoop::run() {
  lower_this_thread_priority();
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stopping_ || !dirty_.empty(); });
    if (stopping_) return;
    // Coalesce a burst: wait a little for more results before fitting.
    wake_.wait_for(lock, kCoalesceWindow, [&] { return stopping_; });
    if (stopping_) return;
    std::set<std::string> presets;
    presets.swap(dirty_);
    lock.unlock();
    for (const auto& preset : presets) {
      try {
        refit(preset);
      } catch (const std::exception& e) {
        log_line("refit " + preset + " failed: " + e.what());
      }
    }
    lock.lock();
  }
}

bool RefitLoop::refit(const std::string& preset) {
  // A model extended by the closed loop has terms in covariates the stored results do not carry:
  // the base form is refitted to the results and the extension's terms are carried onto it.
  const auto current = models_.get(preset);
  const bool extended = current->version != 0 && !current->model.form.terms.empty();
  const auto started = std::chrono::steady_clock::now();
  const auto results = store_.results().fit_rows(preset);
  if (static_cast<int>(results.size()) < min_results_) {
    log_line("refit " + preset + ": " + std::to_string(results.size()) + " results, need " +
             std::to_string(min_results_) + "; the reference model keeps answering");
    return false;
  }
  std::vector<model::Observation> data;
  std::vector<std::int64_t> ids;
  data.reserve(results.size());
  ids.reserve(results.size());
  for (const auto& r : results) {
    model::Observation o;
    o.froude = model::froude_from_rpm(r.rpm, r.drum_diameter_m);
    o.mu_s = r.mu_s;
    o.mu_r = r.mu_r;
    o.aor_deg = r.aor_mean_deg;
    o.sd_deg = r.sd_deg;
    o.drum_diameter_m = r.drum_diameter_m;
    data.push_back(o);
    ids.push_back(r.id);
  }
  const auto fitting = std::chrono::steady_clock::now();
  model::FitOptions options;
  options.model_name = "fit:" + preset;
  model::Model fitted = model::fit_with_fill_error(model::base_form(), data, options);
  fitted.provenance = "refit of " + std::to_string(data.size()) + " " + preset + " results";
  if (extended) fitted = model::carry_extension(fitted, current->model);
  if (extended && model::reads_only_results(current->model.form)) {
    // Terms in the results' own variables (a speed slope by friction, say): the extended form
    // is refitted as a whole, every coefficient following the new results.
    options.start = current->model.params;
    fitted = model::fit_with_fill_error(current->model.form, data, options);
    fitted.provenance = "refit of " + std::to_string(data.size()) + " " + preset +
                        " results with the extended form " + model::describe(fitted.form);
  }
  if (const std::string why = unusable(fitted); !why.empty()) {
    log_line("refit " + preset + ": not published (" + why + "); version " +
             std::to_string(current->version) + " keeps answering");
    return false;
  }

  const auto storing = std::chrono::steady_clock::now();
  const Published published = publish_model(
      store_, models_, fitted, {preset, static_cast<std::int64_t>(fitted.stats.n), ids, nullptr});
  if (on_published_) on_published_();
  const auto ms = [](auto from, auto to) {
    return std::chrono::duration<double, std::milli>(to - from).count();
  };
  const auto done = std::chrono::steady_clock::now();
  char tail[160];
  std::snprintf(tail, sizeof tail,
                ": version %lld from %zu results, chi2/dof %.3g, %.0f ms (read %.0f, fit %.0f, "
                "store %.0f)",
                static_cast<long long>(published.version.id), data.size(), fitted.stats.chi2_dof,
                ms(started, done), ms(started, fitting), ms(fitting, storing), ms(storing, done));
  log_line("refit " + preset + tail);
  return true;
}

}  // namespace repose::service
