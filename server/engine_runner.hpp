// The LocalExecutor's JobRunner: runs a stored job through the DEM engine in-process. Parses the
// job's spec with the one spec parser, runs run_drum with `threads` OpenMP threads, forwards
// progress and a particle snapshot about every simulated second (and the last one with the
// outcome), and turns the DrumResult into a result record (done), a reason (failed/unstable) or
// cancelled. Settled beds are cached on disk by fill key (storage::BedCache in bed_dir), so a
// sweep fills each bed once, also across restarts. A warm-start job rotates on from the nearest
// flow its branch has in flow_dir (storage::FlowStore), and leaves its own flow there.
#pragma once

#include <string>

#include "server/executor/local_executor.hpp"

namespace repose::server {

JobRunner make_engine_runner(int threads, std::string engine_version, std::string bed_dir,
                             std::string flow_dir);

}  // namespace repose::server
