#include "service/closed_loop/diagnosis_json.hpp"

#include <algorithm>
#include <cmath>

#include "model/model_json.hpp"

namespace repose::service {
namespace {

using nlohmann::json;

json opt_number(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? json(*v) : json(nullptr);
}

json finite_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json evidence_json(const model::CandidateResult& c) {
  return {{"f_statistic", finite_or_null(c.vs_baseline.f_statistic)},
          {"p_value", c.vs_baseline.f_p_value},
          {"p_value_bonferroni", c.p_bonferroni},
          {"lr_p_value", c.vs_baseline.lr_p_value},
          {"delta_bic", c.vs_baseline.delta_bic},
          {"delta_bic_penalised", c.delta_bic_penalised},
          {"cv_gain", finite_or_null(c.cv_gain)},
          {"tests_total", c.tests_total},
          {"clear", c.clear},
          {"fragile", c.fragile},
          {"influential_row", c.influential_row > 0 ? json(c.influential_row) : json(nullptr)},
          {"failed", c.failed}};
}

// A single-variable term's centre or knee; null for compounds and freed base parameters.
json x0_json(const model::EffectCandidate& c) {
  if (!c.adds_term || !c.form_term.y.empty()) return nullptr;
  return c.form_term.x0;
}

json candidate_json(const model::CandidateResult& c) {
  json j = {{"term", c.candidate.term},
            {"variables", c.candidate.variables},
            {"fitted", c.fitted},
            {"cross_validated", c.cross_validated},
            {"cv_rmse_deg", finite_or_null(c.figures.cv_rmse_deg)},
            {"rmse_deg", c.figures.rmse_deg},
            {"chi2_dof", opt_number(c.figures.chi2_dof)},
            {"coefficient", c.coefficient},
            {"value", c.value},
            {"stderr", c.stderr_value},
            {"x0", x0_json(c.candidate)},
            {"evidence", evidence_json(c)}};
  j["expression"] = model::expression(c.candidate);
  return j;
}

// An accepted effect: its coefficient as refit in the final model (with every later effect),
// its evidence as judged at its step.
json effect_json(const model::CandidateResult& c, std::size_t step, const model::Model& final) {
  json coeffs = json::object(), errs = json::object();
  const int idx = model::parameter_index(final.form, c.coefficient);
  coeffs[c.coefficient] = idx >= 0 ? final.params[idx] : c.value;
  errs[c.coefficient] = idx >= 0 ? final.std_errors()[idx] : c.stderr_value;
  return {{"step", step},
          {"term", c.candidate.term},
          {"variables", c.candidate.variables},
          {"expression", model::expression(c.candidate)},
          {"x0", x0_json(c.candidate)},
          {"coefficients", coeffs},
          {"stderr", errs},
          {"cv_rmse_deg", finite_or_null(c.figures.cv_rmse_deg)},
          {"evidence", evidence_json(c)}};
}

json remaining_json(const model::Remaining& r) {
  return {{"chi2_dof", opt_number(r.chi2_dof)},
          {"p_value", opt_number(r.p_value)},
          {"noise", r.noise},
          {"best_rejected", r.best_rejected.empty() ? json(nullptr) : json(r.best_rejected)},
          {"reason", r.reason},
          {"verdict", r.verdict}};
}

// Each step's summary and its ten best candidates.
json steps_json(const model::DiagnosisReport& r) {
  json out = json::array();
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const model::DiagnosisStep& s = r.steps[i];
    json best = json::array();
    for (std::size_t k = 0; k < std::min<std::size_t>(s.candidates.size(), 10); ++k)
      best.push_back(candidate_json(s.candidates[k]));
    out.push_back(
        {{"step", i + 1},
         {"tests", s.tests},
         {"tests_total", s.tests_total},
         {"start_cv_rmse_deg", s.start.cv_rmse_deg},
         {"accepted", s.accepted ? json(s.candidates[*s.accepted].candidate.term) : json(nullptr)},
         {"candidates", best}});
  }
  return out;
}

}  // namespace

json error_figures_to_json(const model::ErrorFigures& e) {
  return {{"rmse_deg", e.rmse_deg},
          {"cv_rmse_deg", e.cv_rmse_deg},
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
  json j;
  j["n"] = r.n;
  j["baseline"] = r.baseline;
  j["baseline_free"] = r.baseline_free;
  j["before"] = error_figures_to_json(r.before);
  json effects = json::array();
  // Step i accepted effects[i]: the selection stops at the first step accepting nothing.
  for (std::size_t i = 0; i < r.effects.size(); ++i)
    effects.push_back(effect_json(r.effects[i], i + 1, r.after_model));
  j["effect"] = effects.empty() ? json(nullptr) : effects[0];
  j["effects"] = effects;
  j["after"] = error_figures_to_json(r.after);
  j["remaining"] = remaining_json(r.remaining);
  json outliers = json::array();
  for (const auto& o : r.outliers)
    outliers.push_back({{"row", o.row}, {"residual_deg", o.residual_deg}, {"z", o.z}});
  j["outliers"] = outliers;
  j["excluded_rows"] = r.excluded_rows;
  json cands = json::array();
  if (!r.steps.empty())
    for (const auto& c : r.steps.front().candidates) cands.push_back(candidate_json(c));
  j["candidates"] = cands;
  j["steps"] = steps_json(r);
  j["skipped_constant"] = r.skipped_constant;
  j["criteria"] = {
      {"alpha", options.alpha},
      {"min_cv_gain", options.min_cv_gain},
      {"simpler_tolerance", options.simpler_tolerance},
      {"max_effects", options.max_effects},
      {"outlier_z", options.outlier_z},
      {"exclude_outliers", options.exclude_outliers},
      {"rule",
       "effects are accepted one at a time: at each step the best candidate by cross-validated "
       "RMSE (or a simpler one within simpler_tolerance of it) is accepted only if its F-test "
       "p-value against the model so far times the tests spent in the whole sequence (a hinge "
       "counts each knee) is below alpha, its BIC change plus 2 ln(tests) is negative, its "
       "cross-validated RMSE falls by at least min_cv_gain, and without its most influential row "
       "its F-test p-value stays below alpha and its cross-validated RMSE still falls"}};
  j["verdict"] = r.verdict;
  j["model"] = model::model_to_json(r.after_model);
  return j;
}

}  // namespace repose::service
