// The files of one run directory, as `repose run --out DIR` writes them and the Slurm executor
// reads them from a filesystem it shares with the compute nodes:
//   progress.json  {phase, fraction, eta_s, current_aor_deg, steady, sim_time_s,
//                   particle_steps_per_s}, rewritten while the run goes on;
//   series.csv     t_s,aor_deg (s, deg; 17 significant digits), rewritten with each progress;
//   result.json    spec::run_result_to_json, written once at the end, last.
// Every file is replaced atomically (written beside it, then renamed), so a reader sees a whole
// old or a whole new file. Functions are thread-safe; one writer per directory.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/drum/control.hpp"
#include "server/executor/executor.hpp"

namespace repose::server::run_dir {

inline constexpr const char* kProgressFile = "progress.json";
inline constexpr const char* kSeriesFile = "series.csv";
inline constexpr const char* kResultFile = "result.json";

// Replaces dir/name with text; false when it cannot be written.
bool write_atomically(const std::string& dir, const std::string& name, const std::string& text);

bool write_progress(const std::string& dir, const engine::RunProgress& progress);
bool write_series(const std::string& dir, const std::vector<double>& t_s,
                  const std::vector<double>& aor_deg);
bool write_result(const std::string& dir, const nlohmann::json& result);

// nullopt when the file is absent or not (yet) what the writer writes.
std::optional<RunReport> read_progress(const std::string& dir);
std::optional<storage::Series> read_series(const std::string& dir);
std::optional<nlohmann::json> read_result(const std::string& dir);

}  // namespace repose::server::run_dir
