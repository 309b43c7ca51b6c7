#include "server/engine_runner.hpp"

#include <memory>
#include <optional>

#include "engine/drum/run.hpp"
#include "server/executor/job_result.hpp"
#include "server/snapshot_keeper.hpp"
#include "service/log.hpp"
#include "service/run_job.hpp"
#include "spec/run_result.hpp"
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
    std::optional<storage::FlowStore::Found> warm;
    service::JobStart start;
    start.beds = beds.get();
    if (job.warm_start) {
      warm = service::nearest_flow(*flows, spec);
      if (warm) start.warm = &warm->flow;
      start.flow_out = service::flow_path(*flows, spec, job.id);
    }
    service::JobRun run = service::run_job(spec, start, control);
    engine::DrumResult& result = run.result;
    out.series.t_s = std::move(result.t_s);
    out.series.aor_deg = std::move(result.aor_deg);
    out.snapshot = snapshots.last();
    if (run.bed_store_failed) {
      service::log_line("bed cache: could not store the settled bed " + result.bed.fill_key +
                        " (disk full or not writable); the next job of this fill settles again");
    }
    if (result.status == engine::RunStatus::kCancelled) {
      out.kind = JobOutcome::Kind::kCancelled;
      return out;
    }
    if (result.status != engine::RunStatus::kDone) {
      out.error = service::run_failure(result.status, result.error);
      return out;
    }
    if (run.flow_store_failed) {
      service::log_line("flow store: could not store the flow of job " + std::to_string(job.id) +
                        " (disk full or not writable); later jobs of its branch start elsewhere");
    }
    spec::RunSummary summary = spec::run_summary(result);
    summary.engine_version = engine_version;
    if (warm) summary.warm_start_file = warm->path;
    out.result = job_result(job, spec, summary);
    out.kind = JobOutcome::Kind::kDone;
    return out;
  };
}

}  // namespace repose::server
