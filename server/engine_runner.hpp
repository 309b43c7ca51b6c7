// The LocalExecutor's JobRunner: runs a stored job through the DEM engine in-process. Reads the
// spec resolved at intake (job_result.hpp), runs it with service::run_job (what `repose run`
// runs too) on `threads` OpenMP threads, forwards progress and a particle snapshot about every
// simulated second (and the last one with the outcome), and turns the run into a result record
// (done), a reason (failed/unstable) or cancelled. Settled beds are cached on disk by fill key
// (storage::BedCache in bed_dir), so a sweep fills each bed once, also across restarts. A
// warm-start job rotates on from the nearest flow its branch has in flow_dir
// (storage::FlowStore), and leaves its own flow there.
#pragma once

#include <string>

#include "server/executor/local_executor.hpp"

namespace repose::server {

JobRunner make_engine_runner(int threads, std::string engine_version, std::string bed_dir,
                             std::string flow_dir);

}  // namespace repose::server
