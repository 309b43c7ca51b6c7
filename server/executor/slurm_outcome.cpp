#include "server/executor/slurm_outcome.hpp"

#include <filesystem>
#include <fstream>
#include <vector>

#include "engine/drum/spec.hpp"
#include "server/executor/run_dir.hpp"
#include "server/executor/job_result.hpp"
#include "service/run_job.hpp"
#include "spec/run_result.hpp"

namespace repose::server {
namespace {

// The last few lines of the batch job's output file, for a failure's reason.
std::string output_tail(const std::string& dir, const std::string& slurm_id) {
  std::ifstream in(std::filesystem::path(dir) / ("slurm-" + slurm_id + ".out"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
    if (lines.size() > 3) lines.erase(lines.begin());
  }
  std::string tail;
  for (const std::string& l : lines) tail += (tail.empty() ? "" : " | ") + l;
  if (tail.size() > 400) tail = "..." + tail.substr(tail.size() - 400);
  return tail;
}

// The outcome result.json says.
JobOutcome from_result(const SlurmJobEnd& end, const nlohmann::json& doc,
                       const std::string& engine_version) {
  JobOutcome out;
  std::optional<spec::RunSummary> run = spec::run_summary_from_json(doc);
  if (!run) {
    out.error = "result.json holds no run status";
    return out;
  }
  if (run->status != engine::RunStatus::kDone) {
    out.error = service::run_failure(run->status, run->error);
    return out;
  }
  engine::DrumSpec spec;
  if (auto error = parse_job_spec(end.job, &spec)) {
    out.error = *error;
    return out;
  }
  if (run->engine_version.empty()) run->engine_version = engine_version;
  out.result = job_result(end.job, spec, *run);
  out.kind = JobOutcome::Kind::kDone;
  return out;
}

}  // namespace

JobOutcome conclude_slurm_job(const SlurmJobEnd& end, const std::optional<SlurmJobState>& state,
                              const std::string& engine_version) {
  storage::Series series = run_dir::read_series(end.dir).value_or(storage::Series{});
  if (const auto result = run_dir::read_result(end.dir)) {
    JobOutcome out = from_result(end, *result, engine_version);
    out.series = std::move(series);
    return out;
  }
  JobOutcome out;
  out.series = std::move(series);
  const std::string tail = output_tail(end.dir, end.slurm_id);
  if (!state) {
    out.kind = JobOutcome::Kind::kLost;
    out.error = "Slurm no longer knows job " + end.slurm_id + " and it left no result.json";
    return out;
  }
  if (state->state == "CANCELLED" && end.cancel_requested) {
    out.kind = JobOutcome::Kind::kCancelled;
    return out;
  }
  out.kind = JobOutcome::Kind::kLost;
  out.error = "Slurm job " + end.slurm_id + " ended " + state->state;
  if (state->state == "CANCELLED") out.error += " outside Repose (scancel)";
  std::string detail;
  if (!state->reason.empty() && state->reason != "None") detail += "reason " + state->reason;
  if (!state->exit_code.empty())
    detail += (detail.empty() ? "" : ", ") + std::string("exit code ") + state->exit_code;
  if (!detail.empty()) out.error += " (" + detail + ")";
  if (!tail.empty()) out.error += "; its output ends: " + tail;
  return out;
}

}  // namespace repose::server
