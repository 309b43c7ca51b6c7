// What every executor does with a job at both ends of its run: read the spec it runs (the one
// resolved and stored at intake, with the one spec parser, spec::spec_from_json), and turn a
// finished run's summary into the result record the store keeps. Pure functions; thread-safe.
#pragma once

#include <optional>
#include <string>

#include "engine/drum/spec.hpp"
#include "spec/run_result.hpp"
#include "storage/records.hpp"

namespace repose::server {

// The job's spec document as a run reads it (what `repose run` gets as spec.json): the resolved
// spec stored at intake (spec_json), so a preset changed between queueing and running does not
// change what runs. A document stored before one of today's fields existed lacks it, and takes
// it from its job row's preset. The stored text when it is no object.
std::string job_spec_document(const storage::JobRecord& job);

// The job's spec (from job_spec_document), or the reason it cannot be run ("invalid spec: field:
// message").
std::optional<std::string> parse_job_spec(const storage::JobRecord& job, engine::DrumSpec* spec);

// The result record of `job` (run with `spec`) from its run's summary (status done): its
// numbers, wall time (rotation plus settling), engine version, and the job whose flow it rotated
// on from (from the flow file's name); the contact law is the one compiled in, whatever the
// stored spec says.
storage::ResultRecord job_result(const storage::JobRecord& job, const engine::DrumSpec& spec,
                                 const spec::RunSummary& run);

}  // namespace repose::server
