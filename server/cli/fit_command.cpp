// `repose fit RESULTS.csv [--json] [--out MODEL.json]`: chi-square fit of the paper's eq. 3 to
// drum results; prints coefficients with standard errors, chi2/dof, RMSE, n and the domain.
#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/results_csv.hpp"
#include "model/fill_error.hpp"
#include "model/fit.hpp"
#include "model/model_json.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/model_source.hpp"

namespace repose::cli {
namespace {

struct FitArgs {
  std::string file;
  bool json = false;
  std::string out;
  std::vector<std::string> fixed;
  std::string prior = "auto";
  bool no_scale = false;
};

void print_text(const model::Model& m) {
  const auto names = model::parameter_names(m.form);
  const Eigen::VectorXd se = m.std_errors();
  const model::FitStats& s = m.stats;
  std::cout << "form: " << model::describe(m.form) << "\n";
  std::cout << std::setprecision(5);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    std::cout << "  " << std::setw(8) << std::left << names[i] << std::right << std::setw(12)
              << m.params[k] << "  +/- " << se[k];
    if (m.fixed[i]) std::cout << "  (fixed)";
    if (m.at_bound[i]) std::cout << "  (at bound)";
    std::cout << "\n";
  }
  std::cout << "n " << s.n << ", dof " << s.dof << ", chi2/dof " << s.chi2_dof << ", rmse "
            << s.rmse_deg << " deg\n";
  const model::Domain& d = m.domain;
  std::cout << "domain: Fr [" << d.froude.lo << ", " << d.froude.hi << "], mu_s [" << d.mu_s.lo
            << ", " << d.mu_s.hi << "], mu_r [" << d.mu_r.lo << ", " << d.mu_r.hi << "]\n";
  std::cout << s.message << "\n";
  if (!s.error_model.empty()) std::cout << "errors: " << s.error_model << "\n";
}

void run(const FitArgs& a) {
  const api::ResultsCsv csv = api::parse_results_csv(read_text_file(a.file));
  model::FitOptions opt;
  opt.fixed = a.fixed;
  opt.sd_known = csv.has_sd;
  opt.scale_stderr = !a.no_scale;
  opt.prior_mode = a.prior == "never"    ? model::PriorMode::kNever
                   : a.prior == "always" ? model::PriorMode::kAlways
                                         : model::PriorMode::kAuto;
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
    print_text(m);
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
  cmd->callback([args] {
    try {
      run(*args);
    } catch (const std::exception& e) {
      std::cerr << "repose fit: " << args->file << ": " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace repose::cli
