// What every executor does with a job at both ends of its run: parse the stored spec with the one
// spec parser (api::spec_from_json), and turn a finished run's numbers into the result record the
// store keeps. Pure functions; thread-safe.
#pragma once

#include <optional>
#include <string>

#include "engine/drum/spec.hpp"
#include "storage/records.hpp"

namespace repose::server {

// The job's spec document as a run reads it (what `repose run` gets as spec.json): its stored
// request, with the preset its job row records when the request has none (a job queued before
// the preset was required, when it defaulted to quick). The stored text when it is no object.
std::string job_spec_document(const storage::JobRecord& job);

// The job's spec, or the reason it cannot be run ("invalid spec: field: message").
std::optional<std::string> parse_job_spec(const storage::JobRecord& job, engine::DrumSpec* spec);

// The steady-state numbers of a finished run, as the engine reports them (SI, degrees for AoR).
struct RunNumbers {
  double aor_mean_deg = 0.0;
  double aor_std_deg = 0.0;
  double aor_sd_deg = 0.0;  // standard error of the mean (engine::AorStats::sem_deg)
  double steady_from_s = 0.0;
  double steady_to_s = 0.0;
  bool steady = false;
  std::int64_t n_particles = 0;
  double wall_time_s = 0.0;  // rotation plus settling (0 when the bed came from the cache)
  double particle_steps_per_s = 0.0;
  std::optional<std::int64_t> warm_start_job_id;  // the job whose flow the run rotated on from
};

// The result record of `job` (run with `spec`) by engine `engine_version`; the contact law is the
// one compiled in, whatever the stored spec says.
storage::ResultRecord job_result(const storage::JobRecord& job, const engine::DrumSpec& spec,
                                 const RunNumbers& run, const std::string& engine_version);

}  // namespace repose::server
