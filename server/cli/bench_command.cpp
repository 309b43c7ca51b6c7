// `repose bench`: particle-steps per second of the DEM loop on a flowing drum bed.
#include <sys/resource.h>

#include <cmath>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "engine/drum/bench.hpp"
#include "engine/drum/time_step.hpp"
#include "repose/version.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/spec_args.hpp"

namespace repose::cli {
namespace {

struct BenchArgs {
  SpecArgs spec;
  long long steps = 2000;
  double warmup_s = 0.5;
  int threads = 1;
  bool json = false;
};

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

int bench(BenchArgs a) {
  if (a.spec.preset.empty()) a.spec.preset = "paper";
  auto spec = a.spec.resolve();
  if (!spec) return 2;
  double settle_wall = 0.0;
  bool cached = false;
  auto bed = obtain_bed(*spec, a.spec, a.threads, !a.json, &settle_wall, &cached);
  if (!bed) return 1;
  const double dt = engine::run_time_step(*spec);
  const auto warmup = static_cast<std::int64_t>(std::llround(a.warmup_s / dt));
  const engine::BenchResult r = engine::bench_drum(*spec, *bed, warmup, a.steps, a.threads);
  nlohmann::json j = {
      {"preset", a.spec.preset},
      {"n_particles", r.n_particles},
      {"steps", r.steps},
      {"dt_s", r.dt_s},
      {"threads", r.threads},
      {"wall_time_s", r.wall_time_s},
      {"particle_steps_per_s", r.particle_steps_per_s},
      {"peak_rss_mb", peak_rss_mb()},
      {"warmup_steps", r.warmup_steps},
      {"fill_wall_time_s", settle_wall},
      {"bed_from_cache", cached},
      {"rebuilds", r.rebuilds},
      {"neighbor_pairs", r.neighbor_pairs},
      {"contacts", r.contacts},
      {"aor_deg", r.aor_deg},
      {"engine_version", kVersion},
  };
  if (a.json) {
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << r.n_particles << " particles, " << r.steps << " steps, " << r.threads
              << " threads: " << r.particle_steps_per_s << " particle-steps/s, peak "
              << peak_rss_mb() << " MB\n";
  }
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Time N steps of the rotating drum from a settled, flowing bed (fill excluded)");
  args->spec.add_to(cmd, false);
  cmd->add_option("--steps", args->steps, "Timed steps")->check(CLI::Range(1LL, 100000000LL));
  cmd->add_option("--warmup-s", args->warmup_s, "Simulated seconds of rotation before timing")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", args->threads, "OpenMP threads")->check(CLI::Range(1, 1024));
  cmd->add_flag("--json", args->json, "Print one JSON object");
  cmd->callback([args]() {
    const int rc = bench(*args);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace repose::cli
