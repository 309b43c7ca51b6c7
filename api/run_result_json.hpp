// The JSON form of one drum run's result, shared by `repose run --json` and the job API:
// degrees only here, at the edge, with the unit in every field name. Stateless; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <string_view>

#include "engine/drum/run.hpp"
#include "engine/drum/spec.hpp"

namespace repose::api {

// Status of a run as a word: "done", "cancelled", "unstable" or "invalid".
std::string_view run_status_name(engine::RunStatus status);

// aor_mean_deg, aor_std_deg, steady_from_s, steady_to_s, steady, n_particles, steps, dt_s,
// sim_time_s, wall_time_s, particle_steps_per_s, bulk_density_kg_m3, fill_fraction (realised
// beside requested), psd_d10_d50_d90_m (realised beside requested), engine_version, spec, ...
nlohmann::json run_result_to_json(const engine::DrumSpec& spec, const engine::DrumResult& result);

}  // namespace repose::api
