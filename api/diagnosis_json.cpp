#include "api/diagnosis_json.hpp"

#include <cmath>

#include "model/model_json.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

json opt_number(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? json(*v) : json(nullptr);
}

json finite_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json evidence_json(const model::CandidateResult& c, std::size_t tried) {
  return {{"f_statistic", finite_or_null(c.vs_baseline.f_statistic)},
          {"p_value", c.vs_baseline.f_p_value},
          {"p_value_bonferroni", c.p_bonferroni},
          {"lr_p_value", c.vs_baseline.lr_p_value},
          {"delta_bic", c.vs_baseline.delta_bic},
          {"delta_bic_penalised", c.delta_bic_penalised},
          {"cv_gain", c.cv_gain},
          {"candidates_tried", tried},
          {"clear", c.clear},
          {"failed", c.failed}};
}

json candidate_json(const model::CandidateResult& c, std::size_t tried) {
  json j = {{"term", c.candidate.term},
            {"variables", c.candidate.variables},
            {"fitted", c.fitted},
            {"loo_rmse_deg", finite_or_null(c.figures.cv_rmse_deg)},
            {"rmse_deg", c.figures.rmse_deg},
            {"chi2_dof", opt_number(c.figures.chi2_dof)},
            {"coefficient", c.coefficient},
            {"value", c.value},
            {"stderr", c.stderr_value},
            {"evidence", evidence_json(c, tried)}};
  j["expression"] = model::expression(c.candidate);
  return j;
}

}  // namespace

json error_figures_to_json(const model::ErrorFigures& e) {
  return {{"rmse_deg", e.rmse_deg},
          {"loo_rmse_deg", e.cv_rmse_deg},
          {"cv_method", e.cv_method},
          {"chi2", e.chi2},
          {"chi2_dof", opt_number(e.chi2_dof)},
          {"chi2_p_value", opt_number(e.chi2_p_value)},
          {"bias_deg", e.bias_deg},
          {"dof", e.dof},
          {"free_parameters", e.n_free},
          {"residuals_deg", e.residuals_deg}};
}

json simulated_effect_to_json(const service::SimulatedEffect& s) {
  json runs = json::array();
  for (const auto& r : s.runs)
    runs.push_back({{"value", r.value},
                    {"froude", r.froude},
                    {"rpm", r.rpm},
                    {"aor_deg", r.aor_deg},
                    {"aor_sd_deg", r.aor_sd_deg},
                    {"steady", r.steady},
                    {"wall_time_s", r.wall_time_s},
                    {"n_particles", r.n_particles}});
  model::EffectCandidate c;
  c.form_term = s.term;
  return {{"variable", s.variable},
          {"preset", s.preset},
          {"term", s.term.coefficient},
          {"expression", model::expression(c)},
          {"coefficient", s.coefficient},
          {"stderr", s.coefficient_stderr},
          {"plant_value", s.plant_value},
          {"relative_effect", s.relative_effect},
          {"relative_effect_stderr", s.relative_effect_stderr},
          {"runs", runs},
          {"measured", error_figures_to_json(s.measured.figures)}};
}

json diagnosis_to_json(const model::DiagnosisReport& r, const model::DiagnosisOptions& options) {
  const std::size_t tried = r.candidates.size();
  json j;
  j["n"] = r.n;
  j["baseline"] = r.baseline;
  j["baseline_free"] = r.baseline_free;
  j["before"] = error_figures_to_json(r.before);
  if (r.accepted) {
    const model::CandidateResult& c = r.candidates[*r.accepted];
    json coeffs = json::object(), errs = json::object();
    coeffs[c.coefficient] = c.value;
    errs[c.coefficient] = c.stderr_value;
    j["effect"] = {{"term", c.candidate.term},
                   {"variables", c.candidate.variables},
                   {"coefficients", coeffs},
                   {"stderr", errs},
                   {"evidence", evidence_json(c, tried)}};
  } else {
    j["effect"] = nullptr;
  }
  j["after"] = error_figures_to_json(r.after);
  json cands = json::array();
  for (const auto& c : r.candidates) cands.push_back(candidate_json(c, tried));
  j["candidates"] = cands;
  j["skipped_constant"] = r.skipped_constant;
  j["criteria"] = {{"alpha", options.alpha},
                   {"min_cv_gain", options.min_cv_gain},
                   {"simpler_tolerance", options.simpler_tolerance},
                   {"rule",
                    "accept the best candidate by cross-validated RMSE (or a simpler one within "
                    "simpler_tolerance of it) only if its F-test p-value times the number of "
                    "candidates tried is below alpha, its BIC change plus 2 ln(candidates) is "
                    "negative and its cross-validated RMSE falls by at least min_cv_gain"}};
  j["verdict"] = r.verdict;
  j["model"] = model::model_to_json(r.after_model);
  return j;
}

}  // namespace repose::api
