// Command-line spec assembly shared by `repose run` and `repose bench`: an optional SPEC.json,
// then --preset and the flag overrides, all validated by spec::spec_from_json (the same parser as
// POST /v1/jobs and the executors). Errors are printed naming the field; the caller exits non-zero.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "engine/drum/control.hpp"
#include "engine/drum/settled_bed.hpp"
#include "engine/drum/spec.hpp"

namespace repose::cli {

// Where settled beds are cached unless --bed-cache says otherwise: $REPOSE_STATE_DIR/beds, else
// $XDG_STATE_HOME/repose/beds, else ~/.local/state/repose/beds (never the working directory).
std::string default_bed_cache();

struct SpecArgs {
  std::string spec_file;
  std::string preset;
  std::optional<double> mu_s, mu_r, rpm;
  std::optional<long long> seed;
  std::string bed_cache = default_bed_cache();  // "" disables the settled-bed cache

  // Adds --preset, --mu-s, --mu-r, --rpm, --seed, --bed-cache to cmd (and SPEC.json if positional).
  void add_to(CLI::App* cmd, bool positional_spec);
  // The resolved spec, or nullopt after printing the error to stderr.
  std::optional<engine::DrumSpec> resolve() const;
};

// The settled bed for spec (service::obtain_bed): from the cache when present, else settled now
// (and cached). Prints progress to stderr when verbose. nullopt after printing why it failed.
std::optional<engine::SettledBed> obtain_bed(const engine::DrumSpec& spec, const SpecArgs& args,
                                             int threads, bool verbose, double* settle_wall_s,
                                             bool* from_cache);

// To stderr: one settling progress line ("settle: t = ... of at most settle_max_s s, ...").
void print_settle_progress(const engine::RunProgress& p, double settle_max_s);

// To stderr: where the run's bed came from ("bed: N particles from cache KEY" or "... settled in
// T s simulated (W s wall)").
void print_bed(const engine::SettledBed& bed, bool from_cache, double settle_wall_s);

}  // namespace repose::cli
