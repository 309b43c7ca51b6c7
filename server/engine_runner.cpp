#include "server/engine_runner.hpp"

#include <cmath>
#include <memory>

#include "api/spec_json.hpp"
#include "engine/drum/fill_key.hpp"
#include "engine/drum/run.hpp"
#include "server/job_result.hpp"
#include "server/snapshot_keeper.hpp"
#include "service/log.hpp"
#include "storage/bed_cache.hpp"
#include "storage/flow_store.hpp"

namespace repose::server {

// Simulated seconds between the particle snapshots a running job stores.
constexpr double kSnapshotInterval_s = 1.0;

JobRunner make_engine_runner(int threads, std::string engine_version, std::string bed_dir,
                             std::string flow_dir) {
  auto beds = std::make_shared<storage::BedCache>(std::move(bed_dir));
  auto flows = std::make_shared<storage::FlowStore>(std::move(flow_dir));
  return [threads, engine_version, beds, flows](
             const storage::JobRecord& job, const std::atomic<bool>& cancel,
             const std::function<void(const RunReport&)>& report) {
    JobOutcome out;
    engine::DrumSpec spec;
    if (auto error = parse_job_spec(job, &spec)) {
      out.error = *error;
      return out;
    }
    engine::RunControl control;
    control.threads = std::max(1, threads);
    control.cancel = &cancel;
    control.progress_interval_wall_s = 1.0;
    // The particles after every AoR sample; the store gets one per simulated second (with the
    // progress report that follows it) and the last one at the end.
    SnapshotKeeper snapshots(spec.drum_diameter_m, kSnapshotInterval_s);
    control.snapshot_interval_s = spec.sample_interval_s;
    control.on_snapshot = [&snapshots](const engine::ParticleSnapshot& s) { snapshots.offer(s); };
    control.on_progress = [&report, &snapshots](const engine::RunProgress& p) {
      RunReport r;
      r.progress.phase = p.phase;
      r.progress.fraction = p.fraction;
      r.progress.eta_s = p.eta_s;
      r.progress.current_aor_deg = p.current_aor_deg;
      r.progress.steady = p.steady;
      r.particle_steps_per_s = p.particle_steps_per_s;
      if (p.t_s && p.aor_deg) r.series_so_far = storage::Series{*p.t_s, *p.aor_deg};
      r.snapshot = snapshots.take_due();
      report(r);
    };
    const std::string branch = api::branch_key(spec);
    std::optional<storage::FlowStore::Found> warm;
    if (job.warm_start) warm = flows->nearest(branch, {spec.mu_s, spec.mu_r, spec.rpm});
    std::optional<engine::SettledBed> bed;
    if (warm) {
      control.flow_start = &warm->flow;
    } else {
      bed = beds->load(engine::fill_key(spec));
      if (bed) control.settled_bed = &*bed;
    }
    engine::DrumResult result = engine::run_drum(spec, control);
    out.series.t_s = std::move(result.t_s);
    out.series.aor_deg = std::move(result.aor_deg);
    out.snapshot = snapshots.last();
    if (result.status == engine::RunStatus::kCancelled) {
      out.kind = JobOutcome::Kind::kCancelled;
      return out;
    }
    if (result.status != engine::RunStatus::kDone) {
      const std::string why = result.error.empty() ? "no reason given" : result.error;
      out.error = (result.status == engine::RunStatus::kUnstable ? "unstable run: "
                                                                  : "invalid run: ") +
                  why;
      return out;
    }
    if (!std::isfinite(result.aor.mean_deg) || !std::isfinite(result.aor.std_deg)) {
      out.error = "unstable run: the AoR statistics are not finite";
      return out;
    }
    if (job.warm_start && !flows->store(branch, job.id, result.flow_end)) {
      service::log_line("flow store: could not store the flow of job " + std::to_string(job.id) +
                        " (disk full or not writable); later jobs of its branch start elsewhere");
    }
    if (!warm && !bed && !beds->store(result.bed)) {
      service::log_line("bed cache: could not store the settled bed " + result.bed.fill_key +
                        " (disk full or not writable); the next job of this fill settles again");
    }
    RunNumbers numbers;
    numbers.aor_mean_deg = result.aor.mean_deg;
    numbers.aor_std_deg = result.aor.std_deg;
    numbers.aor_sd_deg = result.aor.sem_deg;
    numbers.steady_from_s = result.aor.from_s;
    numbers.steady_to_s = result.aor.to_s;
    numbers.steady = result.aor.steady;
    numbers.n_particles = static_cast<std::int64_t>(result.n_particles);
    numbers.wall_time_s = result.wall_time_s + result.settle_wall_time_s;
    numbers.particle_steps_per_s = result.particle_steps_per_s;
    if (warm) numbers.warm_start_job_id = warm->job_id;
    out.result = job_result(job, spec, numbers, engine_version);
    out.kind = JobOutcome::Kind::kDone;
    return out;
  };
}

}  // namespace repose::server
