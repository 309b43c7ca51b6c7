#include "server/cli/spec_args.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "server/cli/range_check.hpp"
#include "service/run_job.hpp"
#include "spec/presets.hpp"
#include "spec/run_result.hpp"
#include "spec/spec_json.hpp"
#include "storage/bed_cache.hpp"

namespace repose::cli {

std::string default_bed_cache() {
  namespace fs = std::filesystem;
  if (const char* dir = std::getenv("REPOSE_STATE_DIR"); dir && *dir) {
    return (fs::path(dir) / "beds").string();
  }
  if (const char* dir = std::getenv("XDG_STATE_HOME"); dir && *dir) {
    return (fs::path(dir) / "repose" / "beds").string();
  }
  if (const char* home = std::getenv("HOME"); home && *home) {
    return (fs::path(home) / ".local" / "state" / "repose" / "beds").string();
  }
  return (fs::temp_directory_path() / "repose" / "beds").string();
}

void SpecArgs::add_to(CLI::App* cmd, bool positional_spec) {
  if (positional_spec)
    cmd->add_option("spec", spec_file, "SPEC.json: a spec object (fields as in POST /v1/jobs)");
  cmd->add_option("--preset", preset,
                  "Base preset, required unless SPEC.json names one (a run never silently gets "
                  "a fidelity): " +
                      spec::preset_costs_text());
  const engine::DrumSpec d;  // every preset shares these defaults
  auto text = [](double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  };
  // The ranges of the API and the job spec (quantities/input_ranges.hpp), printed by --help.
  cmd->add_option(
         "--mu-s", mu_s,
         "Particle sliding friction mu_s (default: the spec's, else " + text(d.mu_s) + ")")
      ->check(in_range(quantities::kMuS));
  cmd->add_option("--mu-r", mu_r,
                  "Particle rolling friction mu_r, lever arm R* (default: the spec's, else " +
                      text(d.mu_r) + ")")
      ->check(in_range(quantities::kMuR));
  cmd->add_option("--rpm", rpm, "Drum speed [rpm] (default: the spec's, else " + text(d.rpm) + ")")
      ->check(in_range(quantities::kRpm));
  cmd->add_option("--seed", seed,
                  "Seed of the fill, sizes and positions (default: the spec's, else " +
                      std::to_string(d.seed) + ")");
  cmd->add_option("--bed-cache", bed_cache, "Directory of cached settled beds (empty to disable)")
      ->capture_default_str();
}

std::optional<engine::DrumSpec> SpecArgs::resolve() const {
  nlohmann::json body = nlohmann::json::object();
  if (!spec_file.empty()) {
    std::ifstream in(spec_file);
    if (!in) {
      std::cerr << "error: cannot read spec file " << spec_file << "\n";
      return std::nullopt;
    }
    std::stringstream text;
    text << in.rdbuf();
    try {
      body = nlohmann::json::parse(text.str());
    } catch (const nlohmann::json::parse_error& e) {
      std::cerr << "error: " << spec_file << " is not valid JSON: " << e.what() << "\n";
      return std::nullopt;
    }
  }
  if (!body.is_object()) {
    std::cerr << "error: " << spec_file << " must hold a JSON object\n";
    return std::nullopt;
  }
  if (!preset.empty()) body["preset"] = preset;
  if (mu_s) body["mu_s"] = *mu_s;
  if (mu_r) body["mu_r"] = *mu_r;
  if (rpm) body["rpm"] = *rpm;
  if (seed) {
    if (*seed < 0) {
      std::cerr << "error: seed must be a non-negative integer\n";
      return std::nullopt;
    }
    body["seed"] = *seed;
  }
  engine::DrumSpec spec;
  if (auto err = spec::spec_from_json(body, &spec); err && err->missing) {
    std::cerr << "error: --preset is required (or a SPEC.json naming \"preset\", or a resolved "
                 "spec with every field), one of "
              << spec::preset_costs_text() << "\n";
    return std::nullopt;
  }
  if (auto err = spec::spec_from_json(body, &spec)) {
    std::cerr << "error: " << (err->field.empty() ? "" : err->field + ": ") << err->message << "\n";
    return std::nullopt;
  }
  return spec;
}

void print_settle_progress(const engine::RunProgress& p, double settle_max_s) {
  std::cerr << "settle: t = " << p.sim_time_s << " of at most " << settle_max_s << " s, "
            << p.particle_steps_per_s << " particle-steps/s, eta (whole run) " << p.eta_s << " s\n";
}

void print_bed(const engine::SettledBed& bed, bool from_cache, double settle_wall_s) {
  if (from_cache)
    std::cerr << "bed: " << bed.radius_m.size() << " particles from cache " << bed.fill_key << "\n";
  else
    std::cerr << "bed: " << bed.radius_m.size() << " particles settled in " << bed.settle_time_s
              << " s simulated (" << settle_wall_s << " s wall)\n";
}

std::optional<engine::SettledBed> obtain_bed(const engine::DrumSpec& spec, const SpecArgs& args,
                                             int threads, bool verbose, double* settle_wall_s,
                                             bool* from_cache) {
  std::optional<storage::BedCache> cache;
  if (!args.bed_cache.empty()) cache.emplace(args.bed_cache);
  engine::RunControl control;
  control.threads = threads;
  if (verbose) {
    control.on_progress = [settle_max_s = spec.settle_max_s](const engine::RunProgress& p) {
      print_settle_progress(p, settle_max_s);
    };
  }
  service::ObtainedBed got = service::obtain_bed(spec, cache ? &*cache : nullptr, control);
  *from_cache = got.from_cache;
  *settle_wall_s = got.settle_wall_time_s;
  if (got.status != engine::RunStatus::kDone) {
    std::cerr << "error: settling failed (" << spec::run_status_name(got.status)
              << "): " << got.error << "\n";
    return std::nullopt;
  }
  if (verbose) print_bed(got.bed, got.from_cache, got.settle_wall_time_s);
  if (got.store_failed)
    std::cerr << "warning: could not write the bed cache in " << args.bed_cache << "\n";
  return std::move(got.bed);
}

}  // namespace repose::cli
