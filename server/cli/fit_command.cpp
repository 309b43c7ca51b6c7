// `repose fit RESULTS.csv [--json] [--out MODEL.json]`: chi-square fit of the paper's eq. 3 to
// drum results; prints coefficients with standard errors, chi2/dof, RMSE, n and the domain.
// With --bridge-from CHEAP.csv, the bridged model of server/cli/fit_bridge.hpp instead.
#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/fill_error.hpp"
#include "model/fit.hpp"
#include "model/measurements_csv.hpp"
#include "model/model_json.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/fit_bridge.hpp"
#include "server/cli/model_source.hpp"
#include "server/cli/model_text.hpp"

namespace repose::cli {
namespace {

struct FitArgs {
  std::string file;
  bool json = false;
  std::string out;
  std::vector<std::string> fixed;
  std::string prior = "auto";
  bool no_scale = false;
  BridgeArgs bridge;
};

void run(const FitArgs& a) {
  const model::ResultsCsv csv = model::parse_results_csv(read_text_file(a.file));
  model::FitOptions opt;
  opt.fixed = a.fixed;
  opt.sd_known = csv.has_sd;
  opt.scale_stderr = !a.no_scale;
  opt.prior_mode = names::parse<model::PriorMode>(a.prior).value_or(model::PriorMode::kAuto);
  const std::size_t free = model::kBaseParams - std::min(a.fixed.size(), model::kBaseParams);
  if (csv.observations.size() <= free) {
    throw std::invalid_argument(
        std::to_string(csv.observations.size()) + " results cannot fit " + std::to_string(free) +
        " free parameters with an error estimate: give at least " + std::to_string(free + 1) +
        " results, or hold parameters at the paper's values with --fix");
  }
  // Stated errors are widened by the fill-to-fill scatter when replicates show one
  // (model/fill_error.hpp); unit weights are relative only, so there is nothing to widen.
  const model::Model m = csv.has_sd
                             ? model::fit_with_fill_error(model::base_form(), csv.observations, opt)
                             : model::fit(model::base_form(), csv.observations, opt);
  const nlohmann::json j = model::model_to_json(m);
  if (!a.out.empty()) {
    std::ofstream out(a.out);
    out << j.dump(2) << "\n";
    if (!out) throw std::runtime_error("cannot write '" + a.out + "'");
  }
  if (a.json)
    std::cout << j.dump(2) << "\n";
  else
    print_model_text(std::cout, m);
}

}  // namespace

void add_fit_command(CLI::App& app) {
  auto args = std::make_shared<FitArgs>();
  CLI::App* cmd = app.add_subcommand(
      "fit",
      "Chi-square fit of the AoR model (paper eq. 3) to drum results (CSV: rpm or froude, "
      "mu_s, mu_r, aor_deg, optional aor_sd_deg, drum_diameter_m)");
  cmd->add_option("results", args->file, "results CSV file")->required();
  cmd->add_flag("--json", args->json, "print the fitted model as JSON");
  cmd->add_option("--out", args->out, "also write the fitted model JSON to this file");
  cmd->add_option("--fix", args->fixed, "parameters held at the paper's values (a..f)")
      ->delimiter(',');
  cmd->add_option("--prior", args->prior,
                  "regularise toward the paper's coefficients: auto (only when the data cannot "
                  "determine the parameters), never, always")
      ->check(CLI::IsMember({"auto", "never", "always"}));
  cmd->add_flag("--no-scale-stderr", args->no_scale,
                "do not scale standard errors by sqrt(chi2/dof) when it exceeds 1");
  cmd->add_option("--bridge-from", args->bridge.cheap_file,
                  "results CSV of a cheaper preset: fit its eq. 3 for the shape and correct it "
                  "on RESULTS (the level a refit, further terms chosen by the diagnosis's guards)");
  cmd->add_option("--learning-curve", args->bridge.learning_curve,
                  "with --bridge-from: held-out error of the bridge and of eq. 3 alone built "
                  "from these numbers of RESULTS runs, e.g. 4,8,16,32")
      ->delimiter(',');
  cmd->add_option("--repeats", args->bridge.repeats,
                  "random subsets per learning-curve point (default 20)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", args->bridge.seed, "seed of the learning curve's subsets (default 1)");
  cmd->callback([args] {
    try {
      if (!args->bridge.cheap_file.empty()) {
        args->bridge.faithful_file = args->file;
        args->bridge.json = args->json;
        args->bridge.out = args->out;
        run_fit_bridge(args->bridge);
        return;
      }
      run(*args);
    } catch (const std::exception& e) {
      std::cerr << "repose fit: " << args->file << ": " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace repose::cli
