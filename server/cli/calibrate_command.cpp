// `repose calibrate MEASURED.csv [--prior-mu-s X] [--model M] [--json]`: the (mu_s, mu_r) locus
// consistent with AoR measured at one or more speeds, the point at the prior mu_s, and what the
// drum can identify. `repose calibrate --target-aor-deg X --mu-s X --mu-r X`: the rpm that gives
// a target AoR, or "unreachable" with the reachable range.
#include <iomanip>
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "model/invert.hpp"
#include "model/measurements_csv.hpp"
#include "model/model_json.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/model_source.hpp"
#include "server/cli/range_check.hpp"

namespace repose::cli {
namespace {

struct CalibrateArgs {
  std::string file;
  double prior_mu_s = 0.8;
  std::string model = "paper";
  bool json = false;
  std::optional<double> target_aor_deg, mu_s, mu_r;
  double diameter_m = model::kPaperDrumDiameterM;
  bool extrapolate = false;
};

void run_speed(const CalibrateArgs& a, const model::Model& m) {
  if (!a.mu_s || !a.mu_r) throw std::invalid_argument("--target-aor-deg needs --mu-s and --mu-r");
  model::Observation at;
  at.mu_s = *a.mu_s;
  at.mu_r = *a.mu_r;
  at.drum_diameter_m = a.diameter_m;
  const model::SpeedSolution s = model::rpm_for_target(m, at, *a.target_aor_deg, a.extrapolate);
  if (a.json) {
    nlohmann::json j = model::speed_solution_to_json(s);
    j["model"] = m.name;
    j["target_aor_deg"] = *a.target_aor_deg;
    std::cout << j.dump(2) << "\n";
  } else if (s.reachable) {
    std::cout << "rpm " << s.rpm << " (Fr " << s.froude << ") gives " << *a.target_aor_deg
              << " deg at mu_s " << at.mu_s << ", mu_r " << at.mu_r << " (model " << m.name
              << ")\n";
  } else {
    // A failed answer (exit 1): said on stderr in the CLI's one style, with what is reachable.
    std::cerr << std::setprecision(4) << "repose calibrate: no speed gives " << *a.target_aor_deg
              << " deg at mu_s " << at.mu_s << ", mu_r " << at.mu_r << ": the model (" << m.name
              << ") gives " << s.aor_range_deg.lo << " to " << s.aor_range_deg.hi << " deg for "
              << s.rpm_range.lo << " to " << s.rpm_range.hi << " rpm\n";
  }
  if (!s.reachable) throw CLI::RuntimeError(1);
}

void run_locus(const CalibrateArgs& a, const model::Model& m) {
  const model::ResultsCsv csv =
      model::parse_results_csv(read_text_file(a.file), model::ResultsKind::kMeasurements);
  if (!csv.has_sd)
    throw std::invalid_argument(
        "column 'aor_sd_deg' is required: the locus is defined by the measurement errors");
  model::CalibrateOptions opt;
  opt.prior_mu_s = a.prior_mu_s;
  const model::Calibration c = model::calibrate(m, csv.observations, opt);
  if (a.json) {
    nlohmann::json j = model::calibration_to_json(c, a.prior_mu_s);
    j["model"] = m.name;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout.precision(4);
  std::cout << c.n << " measurements, model " << m.name << ", best chi2 " << c.chi2_min << " (dof "
            << c.dof << ")\n";
  if (c.found) {
    std::cout << "chosen: mu_s " << c.chosen.mu_s << ", mu_r " << c.chosen.mu_r << " (95% ["
              << c.chosen.mu_r_lo << ", " << c.chosen.mu_r_hi << "])"
              << (c.prior_on_locus ? "" : "  -- prior mu_s is off the locus; nearest point")
              << "\n";
  }
  std::cout << "locus (every 8th mu_s):\n  mu_s    mu_r   [lo, hi]\n";
  for (std::size_t i = 0; i < c.locus.size(); i += 8) {
    const auto& p = c.locus[i];
    std::cout << "  " << p.mu_s << "  " << p.mu_r << "  [" << p.mu_r_lo << ", " << p.mu_r_hi
              << "]\n";
  }
  std::cout << c.identifiability << "\n";
  for (const std::string& w : c.warnings) std::cout << "warning: " << w << "\n";
  if (!c.found) throw CLI::RuntimeError(1);
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto a = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Invert the model: (mu_s, mu_r) consistent with measured AoR (CSV: rpm or froude, aor_deg, "
      "aor_sd_deg), or the rpm for a target AoR (--target-aor-deg)");
  cmd->add_option("measured", a->file, "measurements CSV");
  cmd->add_option("--prior-mu-s", a->prior_mu_s,
                  "mu_s to read mu_r at, inside the searched mu_s range (default 0.8)")
      ->check(in_range(quantities::kPriorMuS));
  cmd->add_option("--model", a->model, "paper (default), paper-table4, or a model JSON file");
  cmd->add_option("--target-aor-deg", a->target_aor_deg, "target AoR in deg: solve for the rpm")
      ->check(in_range(quantities::kAorDeg));
  cmd->add_option("--mu-s", a->mu_s, "with --target-aor-deg: sliding friction")
      ->check(in_range(quantities::kMuS));
  cmd->add_option("--mu-r", a->mu_r, "with --target-aor-deg: rolling friction")
      ->check(in_range(quantities::kMuR));
  cmd->add_option("--drum-diameter-m,--diameter-m", a->diameter_m,
                  "with --target-aor-deg: drum diameter in m (--diameter-m is a deprecated alias)")
      ->check(in_range(quantities::kDrumDiameterM));
  cmd->add_flag("--extrapolate", a->extrapolate,
                "with --target-aor-deg: search 0 < Fr < 1, beyond the fitted domain");
  cmd->add_flag("--json", a->json, "print JSON");
  cmd->callback([a] {
    try {
      const model::Model m = load_model(a->model);
      if (a->target_aor_deg) {
        run_speed(*a, m);
      } else if (a->file.empty()) {
        throw std::invalid_argument("give MEASURED.csv, or --target-aor-deg with --mu-s, --mu-r");
      } else {
        run_locus(*a, m);
      }
    } catch (const CLI::RuntimeError&) {
      throw;
    } catch (const std::exception& e) {
      std::cerr << "repose calibrate: " << (a->file.empty() ? "" : a->file + ": ") << e.what()
                << "\n";
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace repose::cli
