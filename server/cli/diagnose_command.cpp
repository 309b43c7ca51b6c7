// `repose diagnose MEASURED.csv`: residuals of measured AoR against a baseline, the effect the
// model lacks (if the evidence is clear), the extended model and the error before and after.
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "service/closed_loop/diagnosis_json.hpp"
#include "model/diagnosis.hpp"
#include "model/measurements_csv.hpp"
#include "model/model_json.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/model_source.hpp"
#include "server/cli/range_check.hpp"
#include "service/closed_loop/trace.hpp"

namespace repose::cli {
namespace {

struct DiagnoseArgs {
  std::string file;
  std::string baseline = "refit";
  bool json = false;
  std::optional<double> mu_s, mu_r;
  double diameter_m = model::kPaperDrumDiameterM;
  model::DiagnosisOptions options;
  std::vector<std::string> covariates;
  bool no_compounds = false;
  bool no_hinges = false;
  std::string out;
  bool simulate = false;
  service::SimulationPlan plan;
  int sim_threads = 0;
};

// "refit", or a model name or file (see model_source.hpp) held fixed.
model::Baseline load_baseline(const std::string& spec) {
  if (spec == "refit") return model::refit_baseline();
  return model::fixed_baseline(load_model(spec));
}

void print_figures(std::ostream& o, const char* label, const model::ErrorFigures& e) {
  o << "  " << label << ": rmse " << e.rmse_deg << " deg, " << e.cv_method << " rmse "
    << e.cv_rmse_deg << " deg, bias " << e.bias_deg << " deg";
  if (e.chi2_dof) o << ", chi2/dof " << *e.chi2_dof << " (p " << *e.chi2_p_value << ")";
  o << ", free parameters " << e.n_free << "\n";
}

void print_text(std::ostream& o, const model::DiagnosisReport& r) {
  o.precision(4);
  o << "diagnosis of " << r.n << " measurements against baseline '" << r.baseline << "'";
  if (!r.baseline_free.empty()) {
    o << " (refit:";
    for (const auto& p : r.baseline_free) o << " " << p;
    o << ")";
  }
  o << "\n";
  print_figures(o, "before", r.before);
  o << "  residuals (deg):";
  for (double v : r.before.residuals_deg) o << " " << v;
  o << "\n";
  if (!r.skipped_constant.empty()) {
    o << "  constant columns (cannot carry an effect):";
    for (const auto& s : r.skipped_constant) o << " " << s;
    o << "\n";
  }
  for (std::size_t k = 0; k < r.steps.size(); ++k) {
    const auto& step = r.steps[k];
    o << "  step " << k + 1 << " (" << step.tests << " tests, Bonferroni count " << step.tests_total
      << "), candidates (best first):\n";
    const std::size_t show = std::min<std::size_t>(step.candidates.size(), k == 0 ? 10 : 5);
    for (std::size_t i = 0; i < show; ++i) {
      const auto& c = step.candidates[i];
      o << "    " << c.candidate.term << ": ";
      if (c.cross_validated)
        o << "cv rmse " << c.figures.cv_rmse_deg << " deg";
      else
        o << "not cross-validated";
      o << ", p " << c.vs_baseline.f_p_value << ", Bonferroni p " << c.p_bonferroni << ", dBIC+pen "
        << c.delta_bic_penalised << (step.accepted == i ? "  [accepted]" : "")
        << (c.fragile ? "  [fragile without row " + std::to_string(c.influential_row) + "]" : "")
        << "\n";
    }
    if (step.candidates.size() > show)
      o << "    ... " << step.candidates.size() - show << " more\n";
  }
  if (r.effects.empty()) o << "  effects: none\n";
  for (std::size_t i = 0; i < r.effects.size(); ++i) {
    const auto& c = r.effects[i];
    const int idx = model::parameter_index(r.after_model.form, c.coefficient);
    o << "  effect " << i + 1 << ": " << model::expression(c.candidate) << ", " << c.coefficient
      << " = " << r.after_model.params[idx] << " +- " << r.after_model.std_errors()[idx] << "\n";
  }
  if (!r.effects.empty()) print_figures(o, "after", r.after);
  o << "  remaining: " << r.remaining.verdict;
  if (r.remaining.chi2_dof) o << " (chi2/dof " << *r.remaining.chi2_dof << ")";
  if (!r.remaining.noise && !r.remaining.reason.empty()) o << "; " << r.remaining.reason;
  o << "\n";
  if (!r.outliers.empty()) {
    o << "  outliers (beyond the robust sd limit)" << (r.excluded_rows.empty() ? "" : ", excluded")
      << ":\n";
    for (const auto& x : r.outliers)
      o << "    row " << x.row << ": residual " << x.residual_deg << " deg, z " << x.z << "\n";
  }
  o << "  verdict: " << r.verdict << "\n";
}

// The variable to trace with the engine: the one named, else the accepted effect's first
// simulable variable.
std::string simulation_variable(const DiagnoseArgs& a, const model::DiagnosisReport& r) {
  if (!a.plan.variable.empty()) return a.plan.variable;
  for (const auto& e : r.effects)
    for (const auto& v : e.candidate.variables)
      if (service::is_simulable(v)) return v;
  throw std::invalid_argument(
      "--simulate: no accepted effect the engine can vary; name one with --sim-variable "
      "(end_wall_mu_s, fill_fraction, drum_length_m, drum_diameter_m, psd_scale)");
}

void print_simulation(std::ostream& o, const service::SimulatedEffect& s) {
  o << "  engine tracing of " << s.variable << " (" << s.runs.size() << " runs, preset " << s.preset
    << "):\n";
  for (const auto& r : s.runs)
    o << "    " << s.variable << " = " << r.value << ", Fr " << r.froude << ": AoR " << r.aor_deg
      << " +- " << r.aor_sd_deg << " deg" << (r.steady ? "" : " (not steady)") << "\n";
  o << "    " << s.term.coefficient << " = " << s.coefficient << " +- " << s.coefficient_stderr
    << "; at the measured drum (" << s.variable << " = " << s.plant_value << ") the AoR changes by "
    << 100.0 * s.relative_effect << " +- " << 100.0 * s.relative_effect_stderr << " %\n";
  print_figures(o, "with it", s.measured.figures);
}

void run_diagnose(const DiagnoseArgs& a) {
  model::MeasurementSet set;
  model::Baseline baseline;
  model::DiagnosisReport report;
  model::DiagnosisOptions options = a.options;
  options.candidates.only_covariates = a.covariates;
  options.candidates.compounds = !a.no_compounds;
  options.candidates.hinges = !a.no_hinges;
  try {
    baseline = load_baseline(a.baseline);
    set = model::parse_measurements_csv(
        read_text_file(a.file), {.mu_s = a.mu_s, .mu_r = a.mu_r, .drum_diameter_m = a.diameter_m});
    set.name = a.file;
    report = model::diagnose(set, baseline, options);
  } catch (const std::exception& e) {
    std::cerr << "repose diagnose: " << a.file << ": " << e.what() << "\n";
    throw CLI::RuntimeError(2);
  }
  nlohmann::json j = service::diagnosis_to_json(report, options);
  std::optional<service::SimulatedEffect> simulated;
  if (a.simulate) {
    try {
      service::SimulationPlan plan = a.plan;
      plan.variable = simulation_variable(a, report);
      engine::RunControl control;
      control.threads = a.sim_threads > 0 ? a.sim_threads : 1;
      simulated = service::simulate_effect(set, baseline, plan, control, options);
    } catch (const std::exception& e) {
      std::cerr << "repose diagnose --simulate: " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    }
    j["simulation"] = service::simulated_effect_to_json(*simulated);
  }
  if (!a.out.empty()) {
    std::ofstream out(a.out);
    out << model::model_to_json(report.after_model).dump(2) << "\n";
    if (!out) {
      std::cerr << "repose diagnose: cannot write '" << a.out << "'\n";
      throw CLI::RuntimeError(1);
    }
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    print_text(std::cout, report);
    if (simulated) print_simulation(std::cout, *simulated);
  }
}

}  // namespace

void add_diagnose_command(CLI::App& app) {
  auto args = std::make_shared<DiagnoseArgs>();
  CLI::App* cmd = app.add_subcommand(
      "diagnose",
      "Residuals of measured AoR against a baseline model, the effects the model lacks, accepted "
      "one at a time (traced among every numeric column, squares, hinges, products and ratios of "
      "two columns), outlying rows, the extended model and the error before and after");
  cmd->add_option("MEASURED.csv", args->file,
                  "measurements: rpm (or froude), aor_deg, mu_s, mu_r, optional aor_sd_deg, "
                  "drum_diameter_m; any other numeric column is a candidate covariate")
      ->required();
  cmd->add_option("--baseline", args->baseline,
                  "refit (the base form refit to the data; default), paper, paper-table4, or a "
                  "model JSON file");
  cmd->add_flag("--json", args->json, "print one JSON document");
  cmd->add_option("--mu-s", args->mu_s, "assumed mu_s when the file has no mu_s column")
      ->check(in_range(quantities::kMuS));
  cmd->add_option("--mu-r", args->mu_r, "assumed mu_r when the file has no mu_r column")
      ->check(in_range(quantities::kMuR));
  cmd->add_option("--drum-diameter-m,--diameter-m", args->diameter_m,
                  "drum diameter when the file has no drum_diameter_m column (--diameter-m is a "
                  "deprecated alias)")
      ->check(in_range(quantities::kDrumDiameterM));
  cmd->add_option("--alpha", args->options.alpha,
                  "family-wise false-discovery probability (Bonferroni over every test of "
                  "every step)")
      ->check(in_range(quantities::kAlpha));
  cmd->add_option("--min-cv-gain", args->options.min_cv_gain,
                  "relative drop of the cross-validated RMSE an effect must bring")
      ->check(CLI::Range(0.0, 0.99));
  cmd->add_option("--covariates", args->covariates,
                  "only these columns are candidates (comma separated)")
      ->delimiter(',');
  cmd->add_flag("--no-compounds", args->no_compounds,
                "do not try products and ratios of two columns");
  cmd->add_flag("--no-hinges", args->no_hinges,
                "do not try hinges (a knee profiled over the data's 10th..90th percentiles)");
  cmd->add_option("--max-effects", args->options.max_effects,
                  "effects accepted one at a time, at most this many")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  cmd->add_flag("--exclude-outliers", args->options.exclude_outliers,
                "diagnose again without the rows beyond --outlier-z robust sd of the final model");
  cmd->add_option("--outlier-z", args->options.outlier_z,
                  "outlier limit in robust standard deviations (1.4826 MAD)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 100.0));
  cmd->add_option("--out", args->out, "write the extended model (JSON) to this file");
  cmd->add_flag("--simulate", args->simulate,
                "trace the effect with engine runs that vary it around the measured conditions");
  cmd->add_option("--sim-variable", args->plan.variable,
                  "quantity the engine varies: end_wall_mu_s, fill_fraction, drum_length_m, "
                  "drum_diameter_m, psd_scale (default: the accepted effect's)");
  cmd->add_option("--sim-at", args->plan.plant_value,
                  "the measured drum's value of that quantity when it is not a column (e.g. the "
                  "end windows' wall friction)");
  cmd->add_option("--sim-values", args->plan.values,
                  "values to simulate (default: the baseline's own value and the measured one)")
      ->delimiter(',');
  cmd->add_option("--sim-preset", args->plan.preset,
                  "engine preset of the runs (tiny, quick, paper)")
      ->capture_default_str();
  cmd->add_option("--sim-speeds", args->plan.max_speeds, "at most this many measured speeds")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  cmd->add_option("--sim-repeats", args->plan.repeats, "runs per value and speed (fill seeds)")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  cmd->add_option("--sim-threads", args->sim_threads, "OpenMP threads per run (default 1)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--sim-seed", args->plan.seed, "first fill seed")->capture_default_str();
  cmd->callback([args] { run_diagnose(*args); });
}

}  // namespace repose::cli
