#include "model/diagnosis_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace repose::model::diagnosis_detail {
namespace {

// Picks checked for fragility per step, at most: each check costs n refits and two
// cross-validations, and a step whose first three checked picks are fragile accepts nothing.
constexpr int kMaxFragilityChecks = 3;

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? "; " : "") + parts[i];
  return out;
}

// The guards of a larger model (one coefficient more) against a smaller one on the same rows.
struct Judgement {
  NestedComparison vs;
  double p_bonferroni = 1.0;
  double delta_bic_penalised = 0.0;
  double cv_gain = 0.0;
  std::vector<std::string> missed;  // the guards it fails, in words
};

NestedComparison nested(const ErrorFigures& small, const ErrorFigures& large) {
  const int n = static_cast<int>(large.residuals_deg.size());
  return compare_nested(small.chi2, small.n_free, large.chi2, small.n_free + 1, n);
}

double cv_gain(const ErrorFigures& small, const ErrorFigures& large) {
  return small.cv_rmse_deg > 0.0 ? 1.0 - large.cv_rmse_deg / small.cv_rmse_deg : 0.0;
}

// Every guard, the cross-validation one only when `large` was cross-validated.
Judgement judge(const ErrorFigures& small, const ErrorFigures& large, bool cross_validated,
                std::size_t tests_total, const DiagnosisOptions& opt) {
  Judgement j;
  j.vs = nested(small, large);
  const double m = static_cast<double>(std::max<std::size_t>(tests_total, 1));
  j.p_bonferroni = std::min(1.0, j.vs.f_p_value * m);
  j.delta_bic_penalised = j.vs.delta_bic + 2.0 * std::log(m);
  if (!(j.p_bonferroni < opt.alpha))
    j.missed.push_back("Bonferroni p " + fmt(j.p_bonferroni) + " >= alpha " + fmt(opt.alpha));
  if (!(j.delta_bic_penalised < 0.0))
    j.missed.push_back("penalised BIC change " + fmt(j.delta_bic_penalised) + " >= 0");
  if (!cross_validated) {
    j.missed.push_back("not cross-validated (F-test p " + fmt(j.vs.f_p_value) + " >= alpha)");
    return j;
  }
  j.cv_gain = cv_gain(small, large);
  if (!(j.cv_gain >= opt.min_cv_gain))
    j.missed.push_back("CV RMSE gain " + fmt(100.0 * j.cv_gain) + " % < " +
                       fmt(100.0 * opt.min_cv_gain) + " %");
  return j;
}

// The setup of the candidate's term at each knee fitted to rows, the one of least chi-square kept
// (its knee in *s). Throws when no knee can be fitted.
Model fit_best_knee(FitSetup* s, const std::vector<double>& knees,
                    std::span<const Observation> rows, const Model& template_model,
                    const Eigen::VectorXd& start) {
  double best = std::numeric_limits<double>::infinity();
  Model out;
  const FitSetup plain = *s;
  for (double x0 : knees) {
    FitSetup at = plain;
    at.form.terms.back().x0 = x0;
    try {
      Model m = fit_setup(at, rows, template_model, start);
      if (m.stats.chi2 < best) {
        best = m.stats.chi2;
        out = std::move(m);
        *s = std::move(at);
      }
    } catch (const DiagnosisStopped&) {
      throw;
    } catch (const std::exception&) {
      // A knee the fit cannot handle is skipped; its test still counts.
    }
  }
  if (!std::isfinite(best)) throw std::runtime_error("no knee could be fitted");
  return out;
}

// A hinge's cross-validated RMSE: its knee is profiled again in every fold, as every other free
// parameter is refit, so the choice of knee is not made with the held-out rows.
double hinge_cv_rmse(const FitSetup& s, const std::vector<double>& knees, const Model& m,
                     const std::vector<Observation>& rows, const Folds& folds) {
  double cv2 = 0.0;
  for (std::size_t j = 0; j < folds.test.size(); ++j) {
    FitSetup at = s;
    const Model mj = fit_best_knee(&at, knees, folds.train[j], m, m.params);
    for (std::size_t i : folds.test[j]) {
      const Observation& o = rows[i];
      const double r =
          o.aor_deg -
          evaluate(mj.form, std::span<const double>(mj.params.data(), mj.params.size()), o);
      cv2 += r * r;
    }
  }
  return std::sqrt(cv2 / static_cast<double>(rows.size()));
}

double candidate_cv(const FitSetup& s, const EffectCandidate& c, const Model& m,
                    const std::vector<Observation>& rows, const Folds& folds) {
  return c.knees.empty() ? cv_rmse(m, s, rows, folds) : hinge_cv_rmse(s, c.knees, m, rows, folds);
}

// Fits the candidate on all rows (a hinge at each knee, keeping the one of least chi-square) and,
// when its F-test p-value is below alpha (else it cannot pass), scores it by cross-validation.
CandidateResult score(const StepStart& st, EffectCandidate c, std::size_t tests_total,
                      const DiagnosisOptions& opt) {
  CandidateResult r;
  r.tests_total = tests_total;
  r.figures.cv_rmse_deg = std::numeric_limits<double>::infinity();
  Eigen::VectorXd start;
  FitSetup s = extend(st.setup, c, st.model.params, &start);
  r.coefficient = s.free.back();
  try {
    if (c.knees.empty()) {
      r.model = fit_setup(s, st.rows, st.model, start);
    } else {
      r.model = fit_best_knee(&s, c.knees, st.rows, st.model, start);
      c.form_term.x0 = s.form.terms.back().x0;
    }
    r.candidate = c;
    r.figures = fit_figures(r.model, s, st.rows, st.sd_given);
    r.figures.cv_method = st.folds.method;
    r.figures.cv_rmse_deg = std::numeric_limits<double>::infinity();
    r.cross_validated = nested(st.figures, r.figures).f_p_value < opt.alpha;
    if (r.cross_validated) r.figures.cv_rmse_deg = candidate_cv(s, c, r.model, st.rows, st.folds);
    const int idx = parameter_index(s.form, r.coefficient);
    r.value = r.model.params[idx];
    r.stderr_value = r.model.std_errors()[idx];
    r.fitted = true;
  } catch (const DiagnosisStopped&) {
    throw;
  } catch (const std::exception& ex) {
    r.candidate = c;
    r.failed = std::string("fit failed: ") + ex.what();
    return r;
  }
  Judgement j = judge(st.figures, r.figures, r.cross_validated, tests_total, opt);
  r.vs_baseline = j.vs;
  r.p_bonferroni = j.p_bonferroni;
  r.delta_bic_penalised = j.delta_bic_penalised;
  r.cv_gain = j.cv_gain;
  if (!r.model.stats.converged) j.missed.push_back("fit did not converge");
  r.clear = j.missed.empty();
  r.failed = joined(j.missed);
  return r;
}

// The best by CV among those not set aside (fragile, or beaten by their main effects), or a
// simpler clear one within the tolerance of it.
std::optional<std::size_t> pick(const std::vector<CandidateResult>& c,
                                const std::vector<bool>& aside, const DiagnosisOptions& opt) {
  std::optional<std::size_t> out;
  std::optional<double> best_cv;
  for (std::size_t i = 0; i < c.size() && !best_cv; ++i)
    if (c[i].cross_validated && !aside[i]) best_cv = c[i].figures.cv_rmse_deg;
  if (!best_cv) return out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (aside[i] || !c[i].clear ||
        c[i].figures.cv_rmse_deg > *best_cv * (1.0 + opt.simpler_tolerance))
      continue;
    if (!out || c[i].candidate.complexity < c[*out].candidate.complexity) out = i;
  }
  return out;
}

// For a compound of x and y: the linear terms of x and y (those the model lacks) added together,
// when they predict better by at least min_cv_gain (what a further effect must bring), in words;
// else empty. Greedy selection
// would otherwise take a product that stands in for two main effects and then patch it.
std::string beaten_by_main_effects(const StepStart& st, const CandidateResult& r,
                                   const std::vector<EffectCandidate>& candidates,
                                   const DiagnosisOptions& opt) {
  if (r.candidate.variables.size() != 2 || !r.candidate.adds_term) return {};
  FitSetup s = st.setup;
  Eigen::VectorXd start = st.model.params;
  std::string names;
  for (const std::string& v : r.candidate.variables) {
    for (const EffectCandidate& c : candidates) {
      if (c.term != "linear(" + v + ")") continue;
      Eigen::VectorXd next;
      s = extend(s, c, start, &next);
      start = next;
      names += (names.empty() ? "" : " + ") + c.term;
    }
  }
  if (s.free.size() < st.setup.free.size() + 2) return {};  // not both left to add
  try {
    const Model m = fit_setup(s, st.rows, st.model, start);
    const double cv = cv_rmse(m, s, st.rows, st.folds);
    if (!(cv <= r.figures.cv_rmse_deg * (1.0 - opt.min_cv_gain))) return {};
    return "its main effects " + names + " predict better (CV RMSE " + fmt(cv) + " deg)";
  } catch (const DiagnosisStopped&) {
    throw;
  } catch (const std::exception&) {
    return {};
  }
}

std::vector<Observation> without(const std::vector<Observation>& rows, std::size_t skip) {
  std::vector<Observation> out;
  out.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (i != skip) out.push_back(rows[i]);
  return out;
}

// What the effect misses without the row that supports it most: the row whose removal moves its
// coefficient furthest toward the value it has without the effect (0 for a term, the current
// value for a freed a or b). Without that row its F-test p-value must stay below alpha (one
// test: the candidate is chosen already) and its cross-validated RMSE must still fall. Sets
// r.influential_row.
std::vector<std::string> fragility(const StepStart& st, CandidateResult& r,
                                   const DiagnosisOptions& opt) {
  Eigen::VectorXd start;
  const FitSetup s = extend(st.setup, r.candidate, st.model.params, &start);
  const int idx = parameter_index(s.form, r.coefficient);
  const double k_all = r.model.params[idx];
  const double toward = k_all >= start[idx] ? 1.0 : -1.0;
  std::optional<std::size_t> worst;
  double worst_shift = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < st.rows.size(); ++i) {
    try {
      const Model m = fit_setup(s, without(st.rows, i), r.model, r.model.params);
      const double shift = toward * (k_all - m.params[idx]);
      if (shift > worst_shift) {
        worst_shift = shift;
        worst = i;
      }
    } catch (const DiagnosisStopped&) {
      throw;
    } catch (const std::exception&) {
      // A row whose removal the fit cannot handle is not the most influential one.
    }
  }
  if (!worst) return {"no fit without any single row"};
  r.influential_row = *worst + 1;
  try {
    const std::vector<Observation> rest = without(st.rows, *worst);
    const Folds folds = make_folds(rest, opt);
    const Model small = fit_setup(st.setup, rest, st.model, st.model.params);
    const ErrorFigures fs = figures_of(small, st.setup, rest, st.sd_given, folds);
    const Model large = fit_setup(s, rest, r.model, r.model.params);
    ErrorFigures fl = fit_figures(large, s, rest, st.sd_given);
    fl.cv_rmse_deg = candidate_cv(s, r.candidate, large, rest, folds);
    std::vector<std::string> missed;
    const double p = nested(fs, fl).f_p_value;
    if (!(p < opt.alpha)) missed.push_back("F-test p " + fmt(p) + " >= alpha " + fmt(opt.alpha));
    if (!(cv_gain(fs, fl) > 0.0))
      missed.push_back("CV RMSE " + fmt(fs.cv_rmse_deg) + " -> " + fmt(fl.cv_rmse_deg) + " deg");
    return missed;
  } catch (const DiagnosisStopped&) {
    throw;
  } catch (const std::exception& e) {
    return {std::string("fit failed: ") + e.what()};
  }
}

}  // namespace

DiagnosisStep run_step(const StepStart& st, const std::vector<EffectCandidate>& candidates,
                       const DiagnosisOptions& options) {
  DiagnosisStep step;
  step.start = st.figures;
  for (const EffectCandidate& c : candidates) step.tests += c.tests();
  step.tests_total = st.tests_before + step.tests;
  for (const EffectCandidate& c : candidates)
    step.candidates.push_back(score(st, c, step.tests_total, options));
  // Cross-validated ones by CV RMSE, then the rest by F-test p-value, failed fits last.
  std::stable_sort(step.candidates.begin(), step.candidates.end(),
                   [](const CandidateResult& x, const CandidateResult& y) {
                     if (x.cross_validated != y.cross_validated) return x.cross_validated;
                     if (x.cross_validated) return x.figures.cv_rmse_deg < y.figures.cv_rmse_deg;
                     if (x.fitted != y.fitted) return x.fitted;
                     return x.vs_baseline.f_p_value < y.vs_baseline.f_p_value;
                   });
  std::vector<bool> aside(step.candidates.size(), false);
  for (int check = 0; check < kMaxFragilityChecks;) {
    const std::optional<std::size_t> p = pick(step.candidates, aside, options);
    if (!p) break;
    CandidateResult& r = step.candidates[*p];
    aside[*p] = true;
    if (const std::string why = beaten_by_main_effects(st, r, candidates, options); !why.empty()) {
      r.clear = false;
      r.failed = why;
      continue;
    }
    ++check;
    const std::vector<std::string> missed = fragility(st, r, options);
    if (missed.empty()) {
      step.accepted = p;
      break;
    }
    r.fragile = true;
    r.clear = false;
    r.failed = "fragile: without row " + std::to_string(r.influential_row) +
               " (the most influential) " + joined(missed);
  }
  return step;
}

}  // namespace repose::model::diagnosis_detail
