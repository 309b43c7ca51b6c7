#include "service/run_job.hpp"

#include <chrono>
#include <cmath>

#include "engine/drum/fill_key.hpp"
#include "engine/drum/settle.hpp"
#include "spec/spec_hash.hpp"
#include "storage/flow_file.hpp"

namespace repose::service {

ObtainedBed obtain_bed(const engine::DrumSpec& spec, const storage::BedCache* beds,
                       const engine::RunControl& control) {
  ObtainedBed out;
  if (beds) {
    if (auto bed = beds->load(engine::fill_key(spec))) {
      out.bed = std::move(*bed);
      out.from_cache = true;
      return out;
    }
  }
  engine::SettleResult s = engine::settle_bed(spec, control);
  out.status = s.status;
  out.error = std::move(s.error);
  out.settle_wall_time_s = s.wall_time_s;
  if (s.status != engine::RunStatus::kDone) return out;
  out.bed = std::move(s.bed);
  out.store_failed = beds && !beds->store(out.bed);
  return out;
}

JobRun run_job(const engine::DrumSpec& spec, const JobStart& start, engine::RunControl control) {
  JobRun run;
  ObtainedBed bed;
  if (start.warm) {
    control.flow_start = start.warm;
  } else {
    bed = obtain_bed(spec, start.beds, control);
    run.bed_from_cache = bed.from_cache;
    run.bed_store_failed = bed.store_failed;
    if (bed.status != engine::RunStatus::kDone) {
      run.result.status = bed.status;
      run.result.error = bed.error;
      run.result.settle_wall_time_s = bed.settle_wall_time_s;
      return run;
    }
    control.settled_bed = &bed.bed;
  }
  run.result = engine::run_drum(spec, control);
  if (!start.warm) {
    // The bed came from the cache or was settled above: run_drum only copied it.
    run.result.settle_wall_time_s = bed.settle_wall_time_s;
    if (!bed.from_cache) run.result.settle_steps = bed.bed.settle_steps;
  }
  engine::DrumResult& r = run.result;
  if (r.status == engine::RunStatus::kDone &&
      (!std::isfinite(r.aor.mean_deg) || !std::isfinite(r.aor.std_deg))) {
    r.status = engine::RunStatus::kUnstable;
    r.error = "the AoR statistics are not finite";
  }
  if (r.status == engine::RunStatus::kDone && !start.flow_out.empty())
    run.flow_store_failed = !storage::write_flow_state(start.flow_out, r.flow_end);
  return run;
}

std::string run_failure(engine::RunStatus status, const std::string& error) {
  const char* what = status == engine::RunStatus::kUnstable    ? "unstable run: "
                     : status == engine::RunStatus::kCancelled ? "cancelled run: "
                                                               : "invalid run: ";
  return what + (error.empty() ? std::string("no reason given") : error);
}

std::optional<storage::FlowStore::Found> nearest_flow(const storage::FlowStore& flows,
                                                      const engine::DrumSpec& spec) {
  return flows.nearest(spec::branch_key(spec), {spec.mu_s, spec.mu_r, spec.rpm});
}

std::string flow_path(const storage::FlowStore& flows, const engine::DrumSpec& spec,
                      std::int64_t job_id) {
  return flows.path_of(spec::branch_key(spec), job_id);
}

}  // namespace repose::service
