#include "server/engine_runner.hpp"

#include <cmath>
#include <memory>

#include "api/spec_json.hpp"
#include "engine/contact/model.hpp"
#include "engine/drum/fill_key.hpp"
#include "engine/drum/run.hpp"
#include "service/log.hpp"
#include "storage/bed_cache.hpp"

namespace repose::server {
JobRunner make_engine_runner(int threads, std::string engine_version, std::string bed_dir) {
  auto beds = std::make_shared<storage::BedCache>(std::move(bed_dir));
  return [threads, engine_version, beds](const storage::JobRecord& job,
                                         const std::atomic<bool>& cancel,
                                         const std::function<void(const RunReport&)>& report) {
    JobOutcome out;
    engine::DrumSpec spec;
    const auto doc = nlohmann::json::parse(job.request_json, nullptr, false);
    if (doc.is_discarded()) {
      out.error = "stored spec is not valid JSON";
      return out;
    }
    if (auto error = api::spec_from_json(doc, &spec)) {
      out.error = "invalid spec: " + error->field + ": " + error->message;
      return out;
    }
    engine::RunControl control;
    control.threads = std::max(1, threads);
    control.cancel = &cancel;
    control.progress_interval_wall_s = 1.0;
    control.on_progress = [&report](const engine::RunProgress& p) {
      RunReport r;
      r.progress.phase = p.phase;
      r.progress.fraction = p.fraction;
      r.progress.eta_s = p.eta_s;
      r.progress.current_aor_deg = p.current_aor_deg;
      r.progress.steady = p.steady;
      r.particle_steps_per_s = p.particle_steps_per_s;
      report(r);
    };
    const std::optional<engine::SettledBed> bed = beds->load(engine::fill_key(spec));
    if (bed) control.settled_bed = &*bed;
    engine::DrumResult result = engine::run_drum(spec, control);
    out.series.t_s = std::move(result.t_s);
    out.series.aor_deg = std::move(result.aor_deg);
    if (result.status == engine::RunStatus::kCancelled) {
      out.kind = JobOutcome::Kind::kCancelled;
      return out;
    }
    if (result.status == engine::RunStatus::kUnstable) {
      out.error = "unstable run: " + (result.error.empty() ? "no reason given" : result.error);
      return out;
    }
    if (!std::isfinite(result.aor.mean_deg) || !std::isfinite(result.aor.std_deg)) {
      out.error = "unstable run: the AoR statistics are not finite";
      return out;
    }
    if (!bed && !beds->store(result.bed)) {
      service::log_line("bed cache: could not store the settled bed " + result.bed.fill_key +
               " (disk full or not writable); the next job of this fill settles again");
    }
    storage::ResultRecord& r = out.result;
    r.source = "engine";
    r.preset = job.preset;
    r.mu_s = spec.mu_s;
    r.mu_r = spec.mu_r;
    r.rpm = spec.rpm;
    r.drum_diameter_m = spec.drum_diameter_m;
    r.aor_mean_deg = result.aor.mean_deg;
    r.aor_std_deg = result.aor.std_deg;
    r.steady_from_s = result.aor.from_s;
    r.steady_to_s = result.aor.to_s;
    r.steady = result.aor.steady;
    r.n_particles = result.n_particles;
    r.wall_time_s = result.wall_time_s + result.settle_wall_time_s;
    r.particle_steps_per_s = result.particle_steps_per_s;
    r.engine_version = engine_version;
    r.contact_law = engine::contact_law_label();  // the law that ran, whatever the stored spec says
    r.spec_json = job.spec_json;
    out.kind = JobOutcome::Kind::kDone;
    return out;
  };
}

}  // namespace repose::server
