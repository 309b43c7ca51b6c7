// `repose design --kind grid|sobol|lhs|adaptive ...`: sweep points as CSV (rpm, mu_s, mu_r,
// drum_diameter_m). grid: the paper's 4 x 20 x 20; sobol / lhs: --n space-filling points;
// adaptive: the next --k points where the current fit (--results CSV, or --model) is least sure.
#include <iostream>
#include <string>
#include <vector>

#include "model/design.hpp"
#include "model/fit.hpp"
#include "model/measurements_csv.hpp"
#include "model/predict.hpp"
#include "model/reference_models.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/model_source.hpp"
#include "server/cli/range_check.hpp"

namespace repose::cli {
namespace {

struct DesignArgs {
  std::string kind;
  std::size_t n = 64;
  std::uint64_t seed = 1;
  std::size_t k = 8;
  std::string results;
  std::string model = "paper";
  model::DesignBox box;
  std::size_t candidates = 4096;
  double noise_sd_deg = model::kPaperNoiseSdDeg;
};

void print(const std::vector<model::Observation>& pts, const model::Model* m) {
  std::cout.precision(10);
  std::cout << "rpm,mu_s,mu_r,drum_diameter_m" << (m ? ",aor_deg,se_mean_deg" : "") << "\n";
  for (const model::Observation& o : pts) {
    std::cout << model::rpm_from_froude(o.froude, o.drum_diameter_m) << "," << o.mu_s << ","
              << o.mu_r << "," << o.drum_diameter_m;
    if (m) {
      const model::Prediction p = model::predict(*m, o);
      std::cout << "," << p.aor_deg << "," << p.se_mean_deg;
    }
    std::cout << "\n";
  }
}

void run(const DesignArgs& a) {
  if (!(a.box.rpm_hi > a.box.rpm_lo) || !(a.box.mu_s_hi > a.box.mu_s_lo) ||
      !(a.box.mu_r_hi > a.box.mu_r_lo))
    throw std::invalid_argument("design box: every max must exceed its min");
  if (a.kind == "grid") return print(model::paper_grid(a.box.drum_diameter_m), nullptr);
  if (a.kind == "sobol") return print(model::sobol_design(a.n, a.box, a.seed), nullptr);
  if (a.kind == "lhs") return print(model::latin_hypercube(a.n, a.box, a.seed), nullptr);
  // adaptive
  model::Model current;
  if (!a.results.empty()) {
    const model::ResultsCsv csv = model::parse_results_csv(read_text_file(a.results));
    model::FitOptions opt;
    opt.sd_known = csv.has_sd;
    current = model::fit(model::base_form(), csv.observations, opt);
  } else {
    current = load_model(a.model);
  }
  const auto pool = model::sobol_design(a.candidates, a.box, a.seed);
  print(model::adaptive_next(current, pool, a.k, a.noise_sd_deg), &current);
}

}  // namespace

void add_design_command(CLI::App& app) {
  auto a = std::make_shared<DesignArgs>();
  CLI::App* cmd = app.add_subcommand("design", "Propose sweep points (CSV: rpm,mu_s,mu_r,...)");
  cmd->add_option("--kind", a->kind, "grid | sobol | lhs | adaptive")
      ->required()
      ->check(CLI::IsMember({"grid", "sobol", "lhs", "adaptive"}));
  cmd->add_option("--n", a->n, "points for sobol / lhs (default 64)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", a->seed, "randomisation seed (sobol: 0 = unshifted; default 1)");
  cmd->add_option("--k", a->k, "adaptive: points to propose (default 8)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--results", a->results, "adaptive: results CSV to fit the current model to");
  cmd->add_option("--model", a->model, "adaptive without --results: paper, paper-table4 or FILE");
  cmd->add_option("--candidates", a->candidates,
                  "adaptive: Sobol candidate pool size (default 4096)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--noise-sd-deg", a->noise_sd_deg, "adaptive: expected sd of a new result")
      ->check(CLI::Range(1e-6, 90.0));
  // The box's ranges are those of POST /v1/sweeps's box (quantities/input_ranges.hpp).
  using namespace quantities;
  cmd->add_option("--rpm-min", a->box.rpm_lo, "box: lowest rpm (default 5)")->check(in_range(kRpm));
  cmd->add_option("--rpm-max", a->box.rpm_hi, "box: highest rpm (default 30)")
      ->check(in_range(kRpm));
  cmd->add_option("--mu-s-min", a->box.mu_s_lo, "box (default 0.05)")->check(in_range(kMuS));
  cmd->add_option("--mu-s-max", a->box.mu_s_hi, "box (default 1)")->check(in_range(kMuS));
  cmd->add_option("--mu-r-min", a->box.mu_r_lo, "box (default 0.05)")->check(in_range(kMuR));
  cmd->add_option("--mu-r-max", a->box.mu_r_hi, "box (default 1)")->check(in_range(kMuR));
  cmd->add_option("--diameter-m", a->box.drum_diameter_m, "drum diameter in m (default 0.14)")
      ->check(in_range(kDrumDiameterM));
  cmd->callback([a] {
    try {
      run(*a);
    } catch (const std::exception& e) {
      std::cerr << "repose design: " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace repose::cli
