// run_job: one job's run of a resolved spec, the same steps wherever a job runs: in the daemon
// (the local executor's runner, server/engine_runner.hpp) and in `repose run` (what the Slurm
// executor's batch jobs call on the cluster), so that both run exactly the same thing:
//   1. the start: the flowing state of a warm start, else the settled bed the cache holds under
//      the spec's fill key, else a bed filled and settled now (and stored in the cache);
//   2. the rotation and its statistics (engine::run_drum);
//   3. a run done with non-finite AoR statistics is unstable;
//   4. the flowing state a done run ends in is left where a warm-start job leaves it.
// Thread-safe: concurrent calls share nothing but the stores' files, which are written
// atomically.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "engine/drum/control.hpp"
#include "engine/drum/flow_state.hpp"
#include "engine/drum/run.hpp"
#include "engine/drum/settled_bed.hpp"
#include "engine/drum/spec.hpp"
#include "storage/bed_cache.hpp"
#include "storage/flow_store.hpp"

namespace repose::service {

// A settled bed for a spec: from the cache, or settled now.
struct ObtainedBed {
  engine::RunStatus status = engine::RunStatus::kDone;  // else settling failed, error says why
  std::string error;
  engine::SettledBed bed;
  bool from_cache = false;
  bool store_failed = false;        // settled now, but the cache could not store it
  double settle_wall_time_s = 0.0;  // 0 from the cache
};

// The bed `beds` holds under spec's fill key, else filled and settled now with `control` (its
// progress as phase "settle") and stored in `beds`. beds nullptr: always settled, never stored.
ObtainedBed obtain_bed(const engine::DrumSpec& spec, const storage::BedCache* beds,
                       const engine::RunControl& control);

// What a job's run starts from and where it leaves its state.
struct JobStart {
  const engine::FlowState* warm = nullptr;  // rotate on from this flow; nullptr: from a bed
  const storage::BedCache* beds = nullptr;  // settled beds by fill key; nullptr: no cache
  std::string flow_out;                     // write the end flow here (done runs); "": don't
};

struct JobRun {
  engine::DrumResult result;  // settle_steps and settle_wall_time_s: 0 unless settled now
  bool bed_from_cache = false;
  bool bed_store_failed = false;   // settled a bed the cache could not store (the run goes on)
  bool flow_store_failed = false;  // flow_out could not be written (the run is done)
};

// Runs spec from `start` with `control` (threads, cancel flag, progress and snapshot callbacks;
// its settled_bed and flow_start are set here).
JobRun run_job(const engine::DrumSpec& spec, const JobStart& start, engine::RunControl control);

// A job's failure reason from a run that did not end done: "unstable run: WHY" or
// "invalid run: WHY" (cancelled: "cancelled run: WHY"); WHY "no reason given" when empty.
std::string run_failure(engine::RunStatus status, const std::string& error);

// The warm start a job of spec takes from `flows`: the nearest flow its branch holds
// (spec::branch_key, engine::flow_distance over mu_s, mu_r, rpm), or nullopt.
std::optional<storage::FlowStore::Found> nearest_flow(const storage::FlowStore& flows,
                                                      const engine::DrumSpec& spec);

// Where job `job_id` of spec leaves its flow in `flows` (JobStart::flow_out).
std::string flow_path(const storage::FlowStore& flows, const engine::DrumSpec& spec,
                      std::int64_t job_id);

}  // namespace repose::service
