#include "service/refit/refit_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <optional>

#include "engine/drum/spec.hpp"
#include "model/bridge.hpp"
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

// Eq. 3 (or the closed loop's extended form) fitted to the preset's own results.
model::Model direct_fit(const std::string& preset, const std::vector<model::Observation>& data,
                       const ActiveModel& current, bool extended) {
  model::FitOptions options;
  options.model_name = "fit:" + preset;
  model::Model fitted = model::fit_with_fill_error(model::base_form(), data, options);
  fitted.provenance = "refit of " + std::to_string(data.size()) + " " + preset + " results";
  if (extended) fitted = model::carry_extension(fitted, current.model);
  if (extended && model::reads_only_results(current.model.form)) {
    // Terms in the results' own variables (a speed slope by friction, say): the extended form
    // is refitted as a whole, every coefficient following the new results.
    options.start = current.model.params;
    fitted = model::fit_with_fill_error(current.model.form, data, options);
    fitted.provenance = "refit of " + std::to_string(data.size()) + " " + preset +
                        " results with the extended form " + model::describe(fitted.form);
  }
  fitted.rests_on = {{preset, data.size(), "fit"}};
  return fitted;
}

// The cheap preset's served model corrected on this preset's results (model/bridge.hpp).
model::BridgeReport bridge_from(const ActiveModel& cheap, const std::vector<model::Observation>& data,
                                const std::string& preset) {
  model::Model shape = cheap.model;
  shape.name = cheap.preset + " version " + std::to_string(cheap.version);
  if (shape.rests_on.empty()) shape.rests_on = {{cheap.preset, shape.stats.n, "fit"}};
  model::MeasurementSet set;
  set.name = preset + " results";
  set.rows = data;
  set.sd_given = std::all_of(data.begin(), data.end(),
                             [](const model::Observation& o) { return o.sd_deg > 0.0; });
  set.rpm_given = true;
  return model::bridge(shape, set, preset);
}

}  // namespace

std::map<std::string, std::string> parse_bridges(const std::string& text) {
  std::map<std::string, std::string> out;
  const auto presets = engine::preset_names();
  const auto known = [&](const std::string& p) {
    return std::find(presets.begin(), presets.end(), p) != presets.end();
  };
  std::size_t from = 0;
  while (from < text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string entry = text.substr(from, comma - from);
    from = comma + 1;
    const std::size_t eq = entry.find('=');
    const std::string faithful = entry.substr(0, eq);
    const std::string cheap = eq == std::string::npos ? "" : entry.substr(eq + 1);
    if (!known(faithful) || !known(cheap) || faithful == cheap || out.count(faithful))
      throw std::invalid_argument("'" + entry +
                                  "': expected FAITHFUL=CHEAP, two different presets, each "
                                  "faithful preset once");
    out[faithful] = cheap;
  }
  return out;
}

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
  const bool bridged_now = current->model.name.rfind("bridge:", 0) == 0;
  const bool extended = current->version != 0 && !bridged_now && !current->model.form.terms.empty();
  const auto started = std::chrono::steady_clock::now();
  const auto results = store_.results().fit_rows(preset);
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
    o.sd_deg = model::fit_sd_deg(r.aor_sd_deg, r.aor_std_deg);
    o.drum_diameter_m = r.drum_diameter_m;
    data.push_back(o);
    ids.push_back(r.id);
  }
  const auto fitting = std::chrono::steady_clock::now();
  std::optional<model::Model> fitted;
  if (static_cast<int>(data.size()) >= min_results_) {
    fitted = direct_fit(preset, data, *current, extended);
    if (const std::string why = unusable(*fitted); !why.empty()) {
      log_line("refit " + preset + ": the direct fit is not usable (" + why + ")");
      fitted.reset();
    }
  }
  // The bridge from a cheaper preset, unless the closed loop extended this preset's model.
  std::string choice;
  if (const auto b = bridges_.find(preset); b != bridges_.end() && !extended) {
    const auto cheap = models_.get(b->second);
    if (cheap->version != 0 && data.size() >= model::kMinBridgeRuns) {
      const model::BridgeReport bridged = bridge_from(*cheap, data, preset);
      char why[200];
      std::snprintf(why, sizeof why,
                    "; bridge from %s: cross-validated RMSE %.3g deg, eq. 3 alone %.3g deg",
                    b->second.c_str(), bridged.selection.after.cv_rmse_deg,
                    bridged.direct.cv_rmse_deg);
      choice = why;
      if (unusable(bridged.model).empty() && (!fitted || bridged.preferred)) {
        fitted = bridged.model;
        choice += ": the bridge answers";
      }
    }
  }
  if (!fitted) {
    log_line("refit " + preset + ": " + std::to_string(data.size()) + " results, need " +
             std::to_string(min_results_) + choice + "; version " +
             std::to_string(current->version) + " keeps answering");
    return false;
  }

  const auto storing = std::chrono::steady_clock::now();
  const Published published = publish_model(
      store_, models_, *fitted, {preset, static_cast<std::int64_t>(data.size()), ids, nullptr});
  if (on_published_) on_published_();
  // Presets bridged from this one rest on its fit: they follow it.
  for (const auto& [faithful, cheap] : bridges_)
    if (cheap == preset) schedule(faithful);
  const auto ms = [](auto from, auto to) {
    return std::chrono::duration<double, std::milli>(to - from).count();
  };
  const auto done = std::chrono::steady_clock::now();
  char tail[160];
  std::snprintf(tail, sizeof tail,
                ": version %lld from %zu results, chi2/dof %.3g, %.0f ms (read %.0f, fit %.0f, "
                "store %.0f)",
                static_cast<long long>(published.version.id), data.size(), fitted->stats.chi2_dof,
                ms(started, done), ms(started, fitting), ms(fitting, storing), ms(storing, done));
  log_line("refit " + preset + tail + choice);
  return true;
}

}  // namespace repose::service
