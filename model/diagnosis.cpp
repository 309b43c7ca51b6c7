#include "model/diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <sstream>

#include "model/fit.hpp"
#include "model/reference_models.hpp"

namespace repose::model {
namespace {

std::size_t distinct_count(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return static_cast<std::size_t>(std::unique(v.begin(), v.end()) - v.begin());
}

// The parameters of the base form the dataset can determine when the baseline is refit.
std::vector<std::string> refit_free_parameters(const MeasurementSet& set) {
  std::vector<std::string> free = {"a"};
  if (distinct_count(set.values("froude")) >= 2) free.push_back("b");
  if (distinct_count(set.values("mu_s")) >= 3 && distinct_count(set.values("mu_r")) >= 3) {
    for (const char* p : {"c", "d", "e", "f"}) free.push_back(p);
  }
  return free;
}

// One model to fit: form, starting values, the parameters left free.
struct FitSetup {
  Form form;
  Eigen::VectorXd start;
  std::vector<std::string> free;
  bool sd_known = true;
};

std::vector<std::string> fixed_names(const FitSetup& s) {
  std::vector<std::string> fixed;
  for (const auto& name : parameter_names(s.form))
    if (std::find(s.free.begin(), s.free.end(), name) == s.free.end()) fixed.push_back(name);
  return fixed;
}

Model fit_setup(const FitSetup& s, std::span<const Observation> rows, const Model& template_model,
                const Eigen::VectorXd& start) {
  if (s.free.empty()) {
    // Nothing to fit: the template's numbers, with zero covariance for any added term.
    Model m = template_model;
    m.form = s.form;
    m.params = start;
    const Eigen::Index p = start.size(), old = m.covariance.rows();
    Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(p, p);
    const Eigen::Index keep = std::min(p, old);
    cov.topLeftCorner(keep, keep) = m.covariance.topLeftCorner(keep, keep);
    m.covariance = cov;
    m.fixed.resize(p, true);
    m.at_bound.resize(p, false);
    return m;
  }
  FitOptions opt;
  opt.start = start;
  opt.fixed = fixed_names(s);
  opt.sd_known = s.sd_known;
  // Only the well-determined speed and scale parameters: no prior needed. With c..f free the
  // fitter may regularise toward the paper when the data cannot pin them down.
  opt.prior_mode = s.free.size() > 3 ? PriorMode::kAuto : PriorMode::kNever;
  opt.model_name = template_model.name;
  Model m = fit(s.form, rows, opt);
  if (!m.params.allFinite()) throw std::runtime_error("fit gave non-finite parameters");
  return m;
}

double model_value(const Model& m, const Observation& o) {
  return evaluate(m.form, std::span<const double>(m.params.data(), m.params.size()), o);
}

// Rows of each fold: training copies and held-out indices.
struct Folds {
  std::string method;
  std::vector<std::vector<Observation>> train;
  std::vector<std::vector<std::size_t>> test;
};

Folds make_folds(const std::vector<Observation>& rows, const DiagnosisOptions& opt) {
  Folds f;
  const std::size_t n = rows.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::size_t k = n;
  if (n > opt.loo_max_n) {
    k = static_cast<std::size_t>(std::max(2, opt.k_folds));
    std::mt19937_64 rng(opt.fold_seed);
    for (std::size_t i = n - 1; i > 0; --i) std::swap(order[i], order[rng() % (i + 1)]);
    f.method = "k-fold(" + std::to_string(k) + ")";
  } else {
    f.method = "loo";
  }
  f.test.resize(k);
  for (std::size_t i = 0; i < n; ++i) f.test[i % k].push_back(order[i]);
  f.train.resize(k);
  for (std::size_t j = 0; j < k; ++j) {
    std::vector<bool> held(n, false);
    for (std::size_t i : f.test[j]) held[i] = true;
    for (std::size_t i = 0; i < n; ++i)
      if (!held[i]) f.train[j].push_back(rows[i]);
  }
  return f;
}

ErrorFigures figures_of(const Model& m, const FitSetup& s, const MeasurementSet& set,
                        const Folds& folds) {
  ErrorFigures e;
  const auto& rows = set.rows;
  const std::size_t n = rows.size();
  e.n_free = static_cast<int>(s.free.size());
  e.dof = static_cast<int>(n) - e.n_free;
  double sum2 = 0.0, sum = 0.0;
  for (const Observation& o : rows) {
    const double r = o.aor_deg - model_value(m, o);
    e.residuals_deg.push_back(r);
    sum += r;
    sum2 += r * r;
    e.chi2 += (r / o.sd_deg) * (r / o.sd_deg);
  }
  e.rmse_deg = std::sqrt(sum2 / n);
  e.bias_deg = sum / n;
  if (set.sd_given && e.dof > 0) {
    e.chi2_dof = e.chi2 / e.dof;
    e.chi2_p_value = chi2_sf(e.chi2, e.dof);
  }
  // Cross-validation: refit the free parameters without each fold, predict the fold.
  e.cv_method = folds.method;
  if (s.free.empty()) {
    e.cv_rmse_deg = e.rmse_deg;
    return e;
  }
  double cv2 = 0.0;
  for (std::size_t j = 0; j < folds.test.size(); ++j) {
    const Model mj = fit_setup(s, folds.train[j], m, m.params);
    for (std::size_t i : folds.test[j]) {
      const double r = rows[i].aor_deg - model_value(mj, rows[i]);
      cv2 += r * r;
    }
  }
  e.cv_rmse_deg = std::sqrt(cv2 / n);
  return e;
}

FitSetup extend(const FitSetup& base, const EffectCandidate& c, const Eigen::VectorXd& start,
                Eigen::VectorXd* new_start) {
  FitSetup s = base;
  if (c.adds_term) {
    s.form.terms.push_back(c.form_term);
    s.form.name = base.form.name + "+" + c.term;
    s.free.push_back(c.form_term.coefficient);
    *new_start = Eigen::VectorXd::Zero(start.size() + 1);
    new_start->head(start.size()) = start;
  } else {
    s.free.push_back(c.free_parameter);
    *new_start = start;
  }
  return s;
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

}  // namespace

Baseline refit_baseline() {
  Baseline b;
  b.name = "refit";
  b.model = *reference_model("paper");
  b.model.name = "refit";
  b.refit = true;
  return b;
}

Baseline fixed_baseline(const Model& model) {
  Baseline b;
  b.name = model.name;
  b.model = model;
  b.refit = false;
  return b;
}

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
  if (baseline.refit) s.free = refit_free_parameters(set);
  Eigen::VectorXd start(baseline.model.params.size() + 1);
  start.head(baseline.model.params.size()) = baseline.model.params;
  start[start.size() - 1] = coefficient;
  FixedExtension out;
  out.model = fit_setup(s, set.rows, baseline.model, start);
  out.model.name = baseline.name + "+" + term.coefficient;
  out.figures = figures_of(out.model, s, set, make_folds(set.rows, options));
  return out;
}

std::size_t minimum_rows(const MeasurementSet& set, const Baseline& baseline) {
  const std::size_t free = baseline.refit ? refit_free_parameters(set).size() : 0;
  return std::max<std::size_t>(free + 2, 3);
}

DiagnosisReport diagnose(const MeasurementSet& set, const Baseline& baseline,
                         const DiagnosisOptions& options) {
  const std::size_t n = set.size();
  const std::size_t need = minimum_rows(set, baseline);
  if (n < need) {
    throw MeasurementError("too few rows: " + std::to_string(n) +
                           " measurements; the diagnosis against this baseline needs at least " +
                           std::to_string(need) +
                           " (its free parameters, one effect coefficient and one to spare)");
  }
  for (const auto& v : extra_variables(baseline.model.form))
    for (const Observation& o : set.rows)
      if (!variable(o, v))
        throw MeasurementError("the baseline model needs column '" + v +
                               "', which the dataset does not have");

  DiagnosisReport rep;
  rep.n = n;
  rep.baseline = baseline.name;

  FitSetup base;
  base.form = baseline.model.form;
  base.sd_known = set.sd_given;
  if (baseline.refit) base.free = refit_free_parameters(set);
  rep.baseline_free = base.free;
  const Folds folds = make_folds(set.rows, options);

  rep.baseline_model = fit_setup(base, set.rows, baseline.model, baseline.model.params);
  rep.baseline_model.name = baseline.name;
  rep.before = figures_of(rep.baseline_model, base, set, folds);

  CandidateOptions copt = options.candidates;
  copt.baseline_fixed = base.free.empty();
  std::vector<EffectCandidate> cands = generate_candidates(set, copt, &rep.skipped_constant);
  // A term the baseline already has is no candidate.
  std::erase_if(cands, [&](const EffectCandidate& c) {
    return c.adds_term && parameter_index(base.form, c.form_term.coefficient) >= 0;
  });
  const double m = static_cast<double>(std::max<std::size_t>(cands.size(), 1));
  const int p0 = static_cast<int>(base.free.size());

  for (const EffectCandidate& c : cands) {
    CandidateResult r;
    r.candidate = c;
    Eigen::VectorXd start;
    const FitSetup s = extend(base, c, rep.baseline_model.params, &start);
    r.coefficient = s.free.back();
    try {
      r.model = fit_setup(s, set.rows, rep.baseline_model, start);
      r.figures = figures_of(r.model, s, set, folds);
      const int idx = parameter_index(s.form, r.coefficient);
      r.value = r.model.params[idx];
      r.stderr_value = r.model.std_errors()[idx];
      r.fitted = true;
    } catch (const std::exception& ex) {
      r.failed = std::string("fit failed: ") + ex.what();
      r.figures.cv_rmse_deg = std::numeric_limits<double>::infinity();
      rep.candidates.push_back(std::move(r));
      continue;
    }
    r.vs_baseline =
        compare_nested(rep.before.chi2, p0, r.figures.chi2, p0 + 1, static_cast<int>(n));
    r.p_bonferroni = std::min(1.0, r.vs_baseline.f_p_value * m);
    r.delta_bic_penalised = r.vs_baseline.delta_bic + 2.0 * std::log(m);
    r.cv_gain =
        rep.before.cv_rmse_deg > 0.0 ? 1.0 - r.figures.cv_rmse_deg / rep.before.cv_rmse_deg : 0.0;
    std::vector<std::string> miss;
    if (!(r.p_bonferroni < options.alpha))
      miss.push_back("Bonferroni p " + fmt(r.p_bonferroni) + " >= alpha " + fmt(options.alpha));
    if (!(r.delta_bic_penalised < 0.0))
      miss.push_back("penalised BIC change " + fmt(r.delta_bic_penalised) + " >= 0");
    if (!(r.cv_gain >= options.min_cv_gain))
      miss.push_back("CV RMSE gain " + fmt(100.0 * r.cv_gain) + " % < " +
                     fmt(100.0 * options.min_cv_gain) + " %");
    if (!r.model.stats.converged && !s.free.empty()) miss.push_back("fit did not converge");
    r.clear = miss.empty();
    for (std::size_t i = 0; i < miss.size(); ++i) r.failed += (i ? "; " : "") + miss[i];
    rep.candidates.push_back(std::move(r));
  }
  std::stable_sort(rep.candidates.begin(), rep.candidates.end(),
                   [](const CandidateResult& x, const CandidateResult& y) {
                     return x.figures.cv_rmse_deg < y.figures.cv_rmse_deg;
                   });

  // The best by CV, or a simpler one within the tolerance of it, and only with clear evidence.
  if (!rep.candidates.empty() && rep.candidates.front().fitted) {
    const double best_cv = rep.candidates.front().figures.cv_rmse_deg;
    std::optional<std::size_t> pick;
    for (std::size_t i = 0; i < rep.candidates.size(); ++i) {
      const CandidateResult& r = rep.candidates[i];
      if (!r.clear || r.figures.cv_rmse_deg > best_cv * (1.0 + options.simpler_tolerance)) continue;
      if (!pick || r.candidate.complexity < rep.candidates[*pick].candidate.complexity) pick = i;
    }
    rep.accepted = pick;
  }

  std::ostringstream v;
  if (rep.accepted) {
    const CandidateResult& r = rep.candidates[*rep.accepted];
    rep.after = r.figures;
    rep.after_model = r.model;
    rep.after_model.name = baseline.name + "+" + r.candidate.term;
    v << "accepted " << r.candidate.term << ": cross-validated RMSE " << fmt(rep.before.cv_rmse_deg)
      << " -> " << fmt(r.figures.cv_rmse_deg) << " deg, F-test p " << fmt(r.vs_baseline.f_p_value)
      << " (x " << cands.size() << " candidates = " << fmt(r.p_bonferroni) << ")";
  } else {
    rep.after = rep.before;
    rep.after_model = rep.baseline_model;
    v << "no effect accepted among " << cands.size() << " candidates";
    if (!rep.candidates.empty() && rep.candidates.front().fitted)
      v << "; best " << rep.candidates.front().candidate.term << ": "
        << rep.candidates.front().failed;
    if (cands.empty()) v << " (no varying covariate or speed)";
  }
  rep.verdict = v.str();
  return rep;
}

}  // namespace repose::model
