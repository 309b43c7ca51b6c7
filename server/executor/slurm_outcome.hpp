// How a Repose job that Slurm has finished with (or forgotten) ended, from what its run left in
// its attempt directory (run_dir.hpp) and Slurm's last word on it. result.json decides when
// present: the run got to the end and said how it went (read with spec::run_summary_from_json,
// the reader of what `repose run` wrote). Without it the run never finished, and Slurm's state
// says why. Stateless; thread-safe.
#pragma once

#include <optional>
#include <string>

#include "server/executor/executor.hpp"
#include "server/executor/slurm_client.hpp"
#include "storage/records.hpp"

namespace repose::server {

// One batch job to conclude: its Repose job, Slurm job id, attempt directory, and whether Repose
// cancelled it (then a CANCELLED end is kCancelled, else lost).
struct SlurmJobEnd {
  const storage::JobRecord& job;
  const std::string& slurm_id;
  const std::string& dir;
  bool cancel_requested = false;
};

// done (with its result record, stamped `engine_version` when the run's lacks one), failed (the
// run itself failed), cancelled, or lost (state nullopt: Slurm no longer knows it; else failed,
// timed out, out of memory, node lost or cancelled outside Repose), with the series so far.
JobOutcome conclude_slurm_job(const SlurmJobEnd& end, const std::optional<SlurmJobState>& state,
                              const std::string& engine_version);

}  // namespace repose::server
