// The run-result document: the JSON form of one drum run's result, which `repose run --json`
// prints and `repose run --out DIR` writes as result.json, and the Slurm executor reads back.
// Degrees only here, at the edge, with the unit in every field name. RunSummary is the part a
// job's result record is made of: the writer writes it and the reader reads it through the same
// table of keys, and the local executor takes it from the engine's result directly, so both
// executors record the same numbers. Stateless; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "engine/drum/flow_state.hpp"
#include "engine/drum/run.hpp"
#include "engine/drum/spec.hpp"

namespace repose::spec {

// Status of a run as a word: "done", "cancelled", "unstable" or "invalid".
std::string_view run_status_name(engine::RunStatus status);

// What a job records of a finished run.
struct RunSummary {
  engine::RunStatus status = engine::RunStatus::kDone;
  std::string error;  // why, when not kDone
  double aor_mean_deg = 0.0;
  double aor_std_deg = 0.0;
  double aor_sd_deg = 0.0;  // standard error of the mean (engine::AorStats::sem_deg)
  double steady_from_s = 0.0;
  double steady_to_s = 0.0;
  bool steady = false;
  std::int64_t n_particles = 0;
  double wall_time_s = 0.0;         // rotation
  double settle_wall_time_s = 0.0;  // 0 when the bed came from a cache or a flow
  double particle_steps_per_s = 0.0;
  std::string engine_version;   // the engine that ran it
  std::string warm_start_file;  // the flow file it rotated on from; "" for a start at rest
};

// The summary of an engine result (engine_version: this build's; no warm-start file).
RunSummary run_summary(const engine::DrumResult& result);

// The whole document: the summary's fields, mode, steps, settle_steps, dt_s, sim_time_s,
// particle_density_kg_m3, bulk_density_kg_m3 and fill_fraction (realised beside requested),
// psd_d10_d50_d90_m (realised beside requested), fill_key, bed_settled, bed_energy_ratio,
// bed_settle_time_s, spec (spec_to_json), and, for a warm start (warm not null), warm_start:
// {file, mu_s, mu_r, rpm, rotated_before_s} of the flow it rotated on from, warm_file.
nlohmann::json run_result_to_json(const engine::DrumSpec& spec, const engine::DrumResult& result,
                                  const engine::FlowState* warm = nullptr,
                                  const std::string& warm_file = {});

// The summary a document holds; nullopt when it is no object or its status is no status word.
std::optional<RunSummary> run_summary_from_json(const nlohmann::json& doc);

}  // namespace repose::spec
