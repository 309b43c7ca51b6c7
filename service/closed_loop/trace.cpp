#include "service/closed_loop/trace.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

#include "engine/drum/fill_key.hpp"
#include "engine/drum/run.hpp"
#include "engine/drum/spec.hpp"
#include "model/fit.hpp"

namespace repose::service {
namespace {

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

bool has_column(const model::MeasurementSet& set, const std::string& name) {
  return name == "drum_diameter_m" ||
         std::find(set.covariates.begin(), set.covariates.end(), name) != set.covariates.end();
}

// The value of the variable in the drum the baseline model describes (the paper's simulations).
double reference_value(const std::string& variable) {
  engine::DrumSpec paper;
  engine::preset_spec("paper", &paper);
  if (variable == "end_wall_mu_s") return paper.end_wall_mu_s;
  if (variable == "fill_fraction") return paper.fill_fraction;
  if (variable == "drum_length_m") return paper.drum_length_m;
  if (variable == "drum_diameter_m") return paper.drum_diameter_m;
  return paper.psd_scale;
}

void set_variable(engine::DrumSpec* spec, const std::string& variable, double v) {
  if (variable == "end_wall_mu_s") {
    spec->end_wall_mu_s = v;
    spec->periodic_axial = false;  // the walls must exist
  } else if (variable == "fill_fraction") {
    spec->fill_fraction = v;
  } else if (variable == "drum_length_m") {
    spec->drum_length_m = v;
    spec->periodic_axial = false;
  } else if (variable == "drum_diameter_m") {
    spec->drum_diameter_m = v;
  } else {
    spec->psd_scale = v;
  }
}

// Up to k of the sorted distinct values, spread over the range.
std::vector<double> spread(std::vector<double> v, std::size_t k) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  if (v.size() <= k || k == 0) return v;
  std::vector<double> out;
  for (std::size_t i = 0; i < k; ++i) out.push_back(v[i * (v.size() - 1) / (k - 1 ? k - 1 : 1)]);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

const std::vector<std::string>& simulable_variables() {
  static const std::vector<std::string> v = {"end_wall_mu_s", "fill_fraction", "drum_length_m",
                                             "drum_diameter_m", "psd_scale"};
  return v;
}

bool is_simulable(const std::string& variable) {
  const auto& v = simulable_variables();
  return std::find(v.begin(), v.end(), variable) != v.end();
}

SimulatedEffect simulate_effect(const model::MeasurementSet& set, const model::Baseline& baseline,
                                const SimulationPlan& plan, const engine::RunControl& control,
                                const model::DiagnosisOptions& options) {
  if (!is_simulable(plan.variable))
    throw std::invalid_argument("simulate: '" + plan.variable +
                                "' is not a quantity the engine can vary (end_wall_mu_s, "
                                "fill_fraction, drum_length_m, drum_diameter_m, psd_scale)");
  engine::DrumSpec spec;
  if (plan.spec)
    spec = *plan.spec;
  else if (!engine::preset_spec(plan.preset, &spec))
    throw std::invalid_argument("simulate: unknown preset '" + plan.preset + "'");
  if (plan.repeats < 1) throw std::invalid_argument("simulate: repeats must be >= 1");
  const bool end_walls = plan.variable == "end_wall_mu_s";
  if (end_walls && !has_column(set, "drum_length_m"))
    throw std::invalid_argument(
        "simulate end_wall_mu_s: the measurements need a drum_length_m column (the walls' "
        "effect scales with 1 / length)");

  SimulatedEffect out;
  out.variable = plan.variable;
  out.preset = plan.preset;
  if (has_column(set, plan.variable)) {
    out.plant_value = mean(set.values(plan.variable));
  } else if (plan.plant_value) {
    out.plant_value = *plan.plant_value;
  } else {
    throw std::invalid_argument("simulate " + plan.variable +
                                ": the measurements have no such column; give the measured "
                                "drum's value");
  }
  const double ref = reference_value(plan.variable);
  std::vector<double> values = plan.values;
  if (values.empty()) {
    values = {ref, out.plant_value};
    if (std::abs(ref - out.plant_value) <= 1e-12 * std::max(1.0, std::abs(ref)))
      values = {0.8 * out.plant_value, 1.2 * out.plant_value};
  }
  if (spread(values, values.size()).size() < 2)
    throw std::invalid_argument("simulate: needs at least two distinct values of " + plan.variable);

  // The measured conditions: mean friction, the measured fill unless it is what varies.
  spec.mu_s = mean(set.values("mu_s"));
  spec.mu_r = mean(set.values("mu_r"));
  if (plan.variable != "fill_fraction" && has_column(set, "fill_fraction"))
    spec.fill_fraction = mean(set.values("fill_fraction"));
  const std::vector<double> froudes = spread(set.values("froude"), plan.max_speeds);

  std::vector<model::Observation> sims;
  std::map<std::string, engine::SettledBed> beds;  // by fill_key
  for (double v : values) {
    for (double fr : froudes) {
      for (int r = 0; r < plan.repeats; ++r) {
        engine::DrumSpec s = spec;
        set_variable(&s, plan.variable, v);
        s.rpm = model::rpm_from_froude(fr, s.drum_diameter_m);
        s.seed = plan.seed + static_cast<std::uint64_t>(r);
        engine::RunControl run_control = control;
        const auto bed = beds.find(engine::fill_key(s));
        if (bed != beds.end()) run_control.settled_bed = &bed->second;
        engine::DrumResult res = engine::run_drum(s, run_control);
        if (res.status == engine::RunStatus::kCancelled)
          throw std::runtime_error("simulate: cancelled");
        if (res.status != engine::RunStatus::kDone || !(res.aor.mean_deg > 0.0))
          throw std::runtime_error("simulate: run at " + plan.variable + " = " + std::to_string(v) +
                                   " gave no AoR: " + res.error);
        if (bed == beds.end()) beds.emplace(engine::fill_key(s), std::move(res.bed));
        SimulatedRun run{v,
                         fr,
                         s.rpm,
                         res.aor.mean_deg,
                         res.aor.std_deg,
                         res.aor.steady,
                         res.wall_time_s,
                         res.n_particles};
        out.runs.push_back(run);
        model::Observation o;
        o.froude = fr;
        o.mu_s = s.mu_s;
        o.mu_r = s.mu_r;
        o.drum_diameter_m = s.drum_diameter_m;
        o.aor_deg = res.aor.mean_deg;
        o.covariates[plan.variable] = v;
        if (end_walls) o.covariates["drum_length_m"] = s.drum_length_m;
        sims.push_back(o);
      }
    }
  }

  // The effect's size from the runs: a(1 + b Fr) P times the term, P held at the paper's shape.
  model::Form form = model::base_form();
  if (end_walls) {
    out.term = {"k_end_wall", model::TermKind::kRatio, "end_wall_mu_s", 0.0, "drum_length_m", 0.0};
  } else {
    out.term = {"k_" + plan.variable, model::TermKind::kLinear, plan.variable, ref, "", 0.0};
  }
  form.terms.push_back(out.term);
  form.name = "paper-eq3+" + out.term.coefficient;
  model::FitOptions fo;
  fo.sd_known = false;  // the runs' scatter, not their time-series sd, sets the weights
  fo.prior_mode = model::PriorMode::kNever;
  fo.fixed = {"c", "d", "e", "f"};
  if (froudes.size() < 2) fo.fixed.push_back("b");
  fo.model_name = "simulated-" + plan.variable;
  const std::size_t free = 7 - fo.fixed.size();
  if (sims.size() < free + 1)
    throw std::invalid_argument("simulate: " + std::to_string(sims.size()) +
                                " runs cannot size the effect; use more values or speeds");
  const model::Model fitted = model::fit(form, sims, fo);
  const int k = model::parameter_index(form, out.term.coefficient);
  out.coefficient = fitted.params[k];
  out.coefficient_stderr = fitted.std_errors()[k];

  // Apply it to the measured drum.
  model::MeasurementSet measured = set;
  if (!has_column(set, plan.variable)) {
    for (auto& o : measured.rows) o.covariates[plan.variable] = out.plant_value;
    measured.covariates.push_back(plan.variable);
  }
  const double length = end_walls ? mean(measured.values("drum_length_m")) : 1.0;
  const double phi = end_walls ? out.plant_value / length : out.plant_value - ref;
  out.relative_effect = out.coefficient * phi;
  out.relative_effect_stderr = out.coefficient_stderr * std::abs(phi);
  out.measured =
      model::extend_with_fixed_term(measured, baseline, out.term, out.coefficient, options);
  return out;
}

}  // namespace repose::service
