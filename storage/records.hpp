// The records kept in the store: jobs and their queue states, AoR series, steady-state results,
// model versions, sweeps and particle snapshots. Plain value types; units in the field names.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "names/enum_names.hpp"

namespace repose::storage {

enum class JobStatus { kQueued, kRunning, kDone, kFailed, kCancelled };

// The names the jobs table, the API and the metrics write the statuses as.
inline constexpr names::EnumName<JobStatus> kJobStatusNames[] = {
    {JobStatus::kQueued, "queued"},
    {JobStatus::kRunning, "running"},
    {JobStatus::kDone, "done"},
    {JobStatus::kFailed, "failed"},
    {JobStatus::kCancelled, "cancelled"}};
static_assert(names::is_dense(kJobStatusNames));
constexpr std::span<const names::EnumName<JobStatus>> enum_names(JobStatus) {
  return kJobStatusNames;
}

struct JobRecord {
  std::int64_t id = 0;
  std::string request_json;  // the spec document as posted
  std::string spec_json;     // the full resolved spec
  std::string spec_hash;
  std::string preset;
  JobStatus status = JobStatus::kQueued;
  double progress = 0.0;  // 0..1
  std::optional<double> eta_s;
  std::string phase;
  std::optional<double> current_aor_deg;
  bool steady = false;
  int attempts = 0;  // runs interrupted by a server crash or lost by a batch system
  std::string error;
  bool cancel_requested = false;
  std::string created_at, started_at, finished_at, updated_at;
  std::string executor_ref;  // where it runs outside this process (a Slurm job id), else empty
  bool warm_start = false;   // branch from the nearest finished flow of its spec's branch
  std::string label{};       // the campaign it was posted for, or empty
};

// What a new job needs; the store fills in the rest.
struct NewJob {
  std::string request_json;
  std::string spec_json;
  std::string spec_hash;
  std::string preset;
  bool warm_start = false;
  std::string label{};  // the campaign it is posted for, or empty; not part of its identity
};

// Which jobs a listing wants, newest first: a status, a label (empty: any), at most `limit`,
// after skipping `offset` or only those older than job `before_id` (a cursor: a page that does
// not shift as jobs arrive).
struct JobQuery {
  std::optional<JobStatus> status;
  std::string label;
  std::int64_t limit = 100;
  std::int64_t offset = 0;
  std::optional<std::int64_t> before_id;
};

// A running job's latest progress report.
struct JobProgress {
  std::string phase;
  double fraction = 0.0;
  double eta_s = 0.0;
  double current_aor_deg = 0.0;
  bool steady = false;
};

struct Series {
  std::vector<double> t_s;
  std::vector<double> aor_deg;
};

// A job's particles at one moment, for a picture of the bed. Positions are in the drum's
// cross-section, in m from the axis: the axis runs along y, so x is horizontal and z vertical
// (up). Float precision is plenty for a picture.
struct JobSnapshot {
  double t_s = 0.0;  // rotation time of the state [s]
  double drum_diameter_m = 0.0;
  // One entry per particle, all four the same length.
  std::vector<float> x_m, z_m, radius_m, speed_m_s;

  std::size_t size() const { return radius_m.size(); }
};

// One steady-state AoR result, from a finished job or imported.
struct ResultRecord {
  std::int64_t id = 0;
  std::optional<std::int64_t> job_id;
  std::string source = "engine";  // engine | import:<tag>
  std::string preset;
  double mu_s = 0.0;
  double mu_r = 0.0;
  double rpm = 0.0;
  double drum_diameter_m = 0.0;
  double aor_mean_deg = 0.0;
  double aor_std_deg = 0.0;          // std of the series over the steady window
  std::optional<double> aor_sd_deg;  // the error of aor_mean_deg, which the fit weights by
  std::optional<double> steady_from_s;
  std::optional<double> steady_to_s;
  bool steady = false;
  std::optional<std::int64_t> n_particles;
  std::optional<double> wall_time_s;
  std::optional<double> particle_steps_per_s;
  std::optional<std::int64_t> warm_start_job_id;  // the job whose flowing state it started from
  std::string engine_version;
  std::string contact_law;
  std::string spec_json;
  std::string created_at;
  // Read back, never written: the fill seed of its spec and its job's warm_start flag (both
  // empty for an imported row without a job), for the identity an export carries.
  std::optional<std::int64_t> seed;
  std::optional<bool> job_warm_start;
};

// One fitted model; the JSON fields hold arrays/objects as text.
struct ModelVersionRecord {
  std::int64_t id = 0;
  std::string preset;
  std::string form;
  std::string coefficients_json;
  std::string covariance_json;
  std::string stderr_json;
  double chi2_dof = 0.0;
  std::int64_t n = 0;
  std::string domain_json;
  std::vector<std::int64_t> result_ids;
  std::string model_json;  // the whole model, enough to predict with it again
  std::string fitted_at;
};

struct SweepRecord {
  std::int64_t id = 0;
  std::string kind;
  std::string request_json;
  std::string created_at;
  std::vector<std::int64_t> job_ids;
};

}  // namespace repose::storage
