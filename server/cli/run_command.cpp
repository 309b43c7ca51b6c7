// `repose run`: one drum simulation from a preset or SPEC.json (service::run_job, what a job of
// `repose serve` runs), printed as one JSON object.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "server/cli/commands.hpp"
#include "server/cli/run_summary_text.hpp"
#include "server/cli/spec_args.hpp"
#include "server/cli/vtk_writer.hpp"
#include "server/executor/run_dir.hpp"
#include "service/run_job.hpp"
#include "spec/run_result.hpp"
#include "storage/bed_cache.hpp"
#include "storage/flow_file.hpp"

namespace repose::cli {
namespace {

struct RunArgs {
  SpecArgs spec;
  int threads = 1;
  std::string out_dir;
  double vtk_every_s = 0.0;
  bool json = false;
  std::string warm_start;  // flow-state file to rotate on from
  std::string flow_out;    // where to write the flowing state the run ends in
};

int run(const RunArgs& a) {
  auto spec = a.spec.resolve();
  if (!spec) return 2;
  if (a.vtk_every_s > 0.0 && a.out_dir.empty()) {
    std::cerr << "error: --vtk-every needs --out DIR\n";
    return 2;
  }
  if (!a.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.out_dir, ec);
    if (ec) {
      std::cerr << "error: cannot create --out directory " << a.out_dir << ": " << ec.message()
                << "\n";
      return 2;
    }
  }
  const bool files = !a.out_dir.empty();
  if (files) {
    engine::RunProgress settling;
    settling.phase = "settle";
    server::run_dir::write_progress(a.out_dir, settling);
  }
  engine::RunControl control;
  control.threads = a.threads;
  service::JobStart start;
  std::optional<storage::BedCache> beds;
  if (!a.spec.bed_cache.empty()) start.beds = &beds.emplace(a.spec.bed_cache);
  std::optional<engine::FlowState> flow;
  if (!a.warm_start.empty()) {
    std::string error;
    flow = storage::read_flow_state(a.warm_start, &error);
    if (!flow) {
      std::cerr << "error: --warm-start: " << error << "\n";
      return 2;
    }
    start.warm = &*flow;
  }
  start.flow_out = a.flow_out;
  bool files_ok = true;
  control.on_progress = [&](const engine::RunProgress& p) {
    if (files) {
      // The series first: a reader that sees this progress finds at least its samples.
      if (p.t_s && p.aor_deg)
        files_ok = server::run_dir::write_series(a.out_dir, *p.t_s, *p.aor_deg) && files_ok;
      files_ok = server::run_dir::write_progress(a.out_dir, p) && files_ok;
    }
    if (a.json) return;
    if (p.phase == "settle") return print_settle_progress(p, spec->settle_max_s);
    std::cerr << "rotate: t = " << p.sim_time_s << " of ~"
              << (p.fraction > 0 ? p.sim_time_s / p.fraction : 0.0) << " s, AoR "
              << p.current_aor_deg << " deg" << (p.steady ? " (steady)" : "") << ", eta " << p.eta_s
              << " s\n";
  };
  std::unique_ptr<VtkWriter> vtk;
  bool vtk_ok = true;
  if (a.vtk_every_s > 0.0) {
    vtk = std::make_unique<VtkWriter>(a.out_dir);
    control.snapshot_interval_s = a.vtk_every_s;
    control.on_snapshot = [&](const engine::ParticleSnapshot& s) {
      vtk_ok = vtk->write(s) && vtk_ok;
    };
  }
  service::JobRun run = service::run_job(*spec, start, control);
  const engine::DrumResult& result = run.result;
  if (!a.json && !start.warm && !result.bed.fill_key.empty())
    print_bed(result.bed, run.bed_from_cache, result.settle_wall_time_s);
  if (run.bed_store_failed)
    std::cerr << "warning: could not write the bed cache in " << a.spec.bed_cache << "\n";
  nlohmann::json j = spec::run_result_to_json(*spec, result, start.warm, a.warm_start);
  j["bed_from_cache"] = run.bed_from_cache;
  if (run.flow_store_failed) {
    std::cerr << "error: could not write --flow-out " << a.flow_out << "\n";
    return 1;
  }
  if (files) {
    // result.json last: its presence says the run is over and every other file is final.
    files_ok = server::run_dir::write_series(a.out_dir, result.t_s, result.aor_deg) && files_ok;
    if (vtk) files_ok = vtk->finish() && vtk_ok && files_ok;
    files_ok = server::run_dir::write_result(a.out_dir, j) && files_ok;
    if (!files_ok) {
      std::cerr << "error: writing output to " << a.out_dir << " failed\n";
      return 1;
    }
  }
  if (a.json) {
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << run_summary_text(j);
  }
  if (result.status != engine::RunStatus::kDone) {
    std::cerr << "error: run " << spec::run_status_name(result.status) << ": " << result.error
              << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Simulate one rotating drum and measure its AoR");
  args->spec.add_to(cmd, true);
  cmd->add_option("--threads", args->threads, "OpenMP threads")->check(CLI::Range(1, 1024));
  cmd->add_option("--out", args->out_dir,
                  "Write progress.json and series.csv (rewritten atomically while it runs), then "
                  "result.json (and VTK files) here");
  cmd->add_option("--vtk-every", args->vtk_every_s, "Write a ParaView snapshot every SECONDS")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--json", args->json, "Print the result as one JSON object");
  cmd->add_option("--warm-start", args->warm_start,
                  "Rotate on from the flowing state in FILE (written by --flow-out of a run with "
                  "the same fill) instead of the settled bed at rest");
  cmd->add_option("--flow-out", args->flow_out,
                  "Write the flowing state the run ends in to FILE, for --warm-start");
  cmd->callback([args]() {
    const int rc = run(*args);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace repose::cli
