#include "model/diagnosis.hpp"

#include <algorithm>
#include <sstream>

#include "model/diagnosis_fit.hpp"
#include "model/diagnosis_step.hpp"
#include "model/reference_models.hpp"

namespace repose::model {

using namespace diagnosis_detail;

namespace {

// True when the candidate is already part of the setup (its term or its freed parameter).
bool already_in(const FitSetup& s, const EffectCandidate& c) {
  const std::string& name = c.adds_term ? c.form_term.coefficient : c.free_parameter;
  if (c.adds_term) return parameter_index(s.form, name) >= 0;
  return std::find(s.free.begin(), s.free.end(), name) != s.free.end();
}

std::string rows_text(const std::vector<std::size_t>& rows) {
  std::string out;
  for (std::size_t i = 0; i < rows.size(); ++i) out += (i ? ", " : "") + std::to_string(rows[i]);
  return out;
}

Remaining remaining_of(const DiagnosisReport& rep, const DiagnosisOptions& opt) {
  Remaining out;
  out.chi2_dof = rep.after.chi2_dof;
  out.p_value = rep.after.chi2_p_value;
  const DiagnosisStep& last = rep.steps.back();
  // The last step's candidates were all rejected; one that passed the Bonferroni F test is
  // evidence of structure left even though another guard turned it down.
  const CandidateResult* best = nullptr;
  const CandidateResult* signal = nullptr;
  for (const CandidateResult& c : last.candidates) {
    if (!c.fitted) continue;
    if (!best) best = &c;
    if (!signal && c.p_bonferroni < opt.alpha) signal = &c;
  }
  const bool chi2_high = out.p_value && *out.p_value < opt.alpha;
  out.noise = !signal && !chi2_high;
  if (const CandidateResult* named = signal ? signal : best) {
    out.best_rejected = named->candidate.term;
    out.reason = named->failed;
  }
  if (out.noise) {
    out.verdict = "consistent with noise";
    return out;
  }
  if (chi2_high)
    out.reason = "chi-square " + fmt(rep.after.chi2) + " on " + std::to_string(rep.after.dof) +
                 " dof (p " + fmt(*out.p_value) + ") with the stated errors" +
                 (out.reason.empty() ? "" : "; best rejected: " + out.reason);
  out.verdict =
      "misfit remains: " +
      (out.best_rejected.empty() ? std::string("no candidate describes it") : out.best_rejected);
  return out;
}

std::string verdict_of(const DiagnosisReport& rep) {
  std::ostringstream v;
  if (rep.effects.empty()) {
    const DiagnosisStep& first = rep.steps.front();
    v << "no effect accepted among " << first.candidates.size() << " candidates (" << first.tests
      << " tests)";
    if (!first.candidates.empty() && first.candidates.front().fitted)
      v << "; best " << first.candidates.front().candidate.term << ": "
        << first.candidates.front().failed;
    if (first.candidates.empty()) v << " (no varying covariate or speed)";
  } else {
    v << "accepted";
    for (std::size_t i = 0; i < rep.effects.size(); ++i) {
      const CandidateResult& e = rep.effects[i];
      v << (i ? ", then " : " ") << e.candidate.term << " (F-test p "
        << fmt(e.vs_baseline.f_p_value) << " x " << e.tests_total
        << " tests = " << fmt(e.p_bonferroni) << ")";
    }
    v << ": cross-validated RMSE " << fmt(rep.before.cv_rmse_deg) << " -> "
      << fmt(rep.after.cv_rmse_deg) << " deg";
  }
  v << "; remaining: " << rep.remaining.verdict;
  if (!rep.outliers.empty() && rep.excluded_rows.empty()) {
    std::vector<std::size_t> rows;
    for (const Outlier& o : rep.outliers) rows.push_back(o.row);
    v << "; outlier rows " << rows_text(rows) << " (kept; exclude_outliers refits without them)";
  }
  return v.str();
}

// The whole forward selection on every row of the set.
DiagnosisReport select_effects(const MeasurementSet& set, const Baseline& baseline,
                               const DiagnosisOptions& options) {
  DiagnosisReport rep;
  rep.n = set.size();
  rep.baseline = baseline.name;

  FitSetup cur;
  cur.form = baseline.model.form;
  cur.sd_known = set.sd_given;
  cur.stop = options.stop;
  cur.free = baseline_free_parameters(set, baseline);
  rep.baseline_free = cur.free;
  const Folds folds = make_folds(set.rows, options);

  rep.baseline_model = fit_setup(cur, set.rows, baseline.model, baseline.model.params);
  rep.baseline_model.name = baseline.name;
  rep.before = figures_of(rep.baseline_model, cur, set.rows, set.sd_given, folds);

  CandidateOptions copt = options.candidates;
  copt.scale_held = std::find(cur.free.begin(), cur.free.end(), "a") == cur.free.end();
  copt.slope_held = std::find(cur.free.begin(), cur.free.end(), "b") == cur.free.end();
  const std::vector<EffectCandidate> all = generate_candidates(set, copt, &rep.skipped_constant);

  Model model = rep.baseline_model;
  ErrorFigures figures = rep.before;
  std::size_t tests = 0;
  std::string name = baseline.name;
  for (int s = 0; s < std::max(1, options.max_effects); ++s) {
    std::vector<EffectCandidate> left;
    for (const EffectCandidate& c : all)
      if (!already_in(cur, c)) left.push_back(c);
    const StepStart start{set.rows, set.sd_given, cur, model, figures, folds, tests};
    rep.steps.push_back(run_step(start, left, options));
    const DiagnosisStep& step = rep.steps.back();
    tests = step.tests_total;
    if (!step.accepted) break;
    const CandidateResult& r = step.candidates[*step.accepted];
    rep.effects.push_back(r);
    Eigen::VectorXd unused;
    cur = extend(cur, r.candidate, model.params, &unused);
    model = r.model;
    figures = r.figures;
    name += "+" + r.candidate.term;
  }
  rep.after = figures;
  rep.after_model = model;
  rep.after_model.name = name;
  rep.remaining = remaining_of(rep, options);
  rep.outliers = find_outliers(rep.after.residuals_deg, options.outlier_z);
  return rep;
}

void check_rows(const MeasurementSet& set, const Baseline& baseline, const std::string& what) {
  const std::size_t need = minimum_rows(set, baseline);
  if (set.size() < need) {
    throw MeasurementError("too few rows: " + std::to_string(set.size()) + " measurements" + what +
                           "; the diagnosis against this baseline needs at least " +
                           std::to_string(need) +
                           " (its free parameters, one effect coefficient and one to spare)");
  }
}

}  // namespace

FixedExtension extend_with_fixed_term(const MeasurementSet& set, const Baseline& baseline,
                                      const Term& term, double coefficient,
                                      const DiagnosisOptions& options) {
  if (set.size() < minimum_rows(set, baseline))
    throw MeasurementError("too few rows: " + std::to_string(set.size()) + " measurements");
  for (const std::string& v : {term.x, term.y})
    for (const Observation& o : set.rows)
      if (!v.empty() && !variable(o, v))
        throw MeasurementError("the term needs column '" + v + "', which the dataset lacks");
  FitSetup s;
  s.form = baseline.model.form;
  s.form.terms.push_back(term);
  s.form.name = baseline.model.form.name + "+" + term.coefficient;
  s.sd_known = set.sd_given;
  s.stop = options.stop;
  s.free = baseline_free_parameters(set, baseline);
  Eigen::VectorXd start(baseline.model.params.size() + 1);
  start.head(baseline.model.params.size()) = baseline.model.params;
  start[start.size() - 1] = coefficient;
  FixedExtension out;
  out.model = fit_setup(s, set.rows, baseline.model, start);
  out.model.name = baseline.name + "+" + term.coefficient;
  out.figures = figures_of(out.model, s, set.rows, set.sd_given, make_folds(set.rows, options));
  return out;
}

std::size_t minimum_rows(const MeasurementSet& set, const Baseline& baseline) {
  const std::size_t free = baseline_free_parameters(set, baseline).size();
  return std::max<std::size_t>(free + 2, 3);
}

DiagnosisReport diagnose(const MeasurementSet& set, const Baseline& baseline,
                         const DiagnosisOptions& options) {
  check_rows(set, baseline, "");
  for (const auto& v : extra_variables(baseline.model.form))
    for (const Observation& o : set.rows)
      if (!variable(o, v))
        throw MeasurementError("the baseline model needs column '" + v +
                               "', which the dataset does not have");
  DiagnosisReport rep = select_effects(set, baseline, options);
  if (!options.exclude_outliers || rep.outliers.empty()) {
    rep.verdict = verdict_of(rep);
    return rep;
  }
  // Once: the outliers of the pass over every row are left out and the selection rerun.
  std::vector<std::size_t> rows;
  for (const Outlier& o : rep.outliers) rows.push_back(o.row);
  const MeasurementSet kept = without_rows(set, rows);
  check_rows(kept, baseline, " once the " + std::to_string(rows.size()) + " outliers are excluded");
  DiagnosisReport again = select_effects(kept, baseline, options);
  again.outliers = std::move(rep.outliers);
  again.excluded_rows = rows;  // before verdict_of, which then lists no kept outliers
  again.verdict = "refit without outlier rows " + rows_text(rows) + ": " + verdict_of(again);
  return again;
}

}  // namespace repose::model
