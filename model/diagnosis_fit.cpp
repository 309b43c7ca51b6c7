#include "model/diagnosis_fit.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "model/fit.hpp"

namespace repose::model::diagnosis_detail {
namespace {

std::vector<std::string> fixed_names(const FitSetup& s) {
  std::vector<std::string> fixed;
  for (const auto& name : parameter_names(s.form))
    if (std::find(s.free.begin(), s.free.end(), name) == s.free.end()) fixed.push_back(name);
  return fixed;
}

double model_value(const Model& m, const Observation& o) {
  return evaluate(m.form, std::span<const double>(m.params.data(), m.params.size()), o);
}

}  // namespace

std::vector<std::string> refit_free_parameters(const MeasurementSet& set) {
  std::vector<std::string> free = {"a"};
  if (distinct_count(set.values("froude")) >= 2) free.push_back("b");
  if (distinct_count(set.values("mu_s")) >= 3 && distinct_count(set.values("mu_r")) >= 3) {
    for (const char* p : {"c", "d", "e", "f"}) free.push_back(p);
  }
  return free;
}

Model fit_setup(const FitSetup& s, std::span<const Observation> rows, const Model& template_model,
                const Eigen::VectorXd& start) {
  if (s.stop.stop_requested()) throw DiagnosisStopped();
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

ErrorFigures fit_figures(const Model& m, const FitSetup& s, const std::vector<Observation>& rows,
                         bool sd_given) {
  ErrorFigures e;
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
  if (sd_given && e.dof > 0) {
    e.chi2_dof = e.chi2 / e.dof;
    e.chi2_p_value = chi2_sf(e.chi2, e.dof);
  }
  return e;
}

double cv_rmse(const Model& m, const FitSetup& s, const std::vector<Observation>& rows,
               const Folds& folds) {
  double cv2 = 0.0;
  for (std::size_t j = 0; j < folds.test.size(); ++j) {
    const Model mj = s.free.empty() ? m : fit_setup(s, folds.train[j], m, m.params);
    for (std::size_t i : folds.test[j]) {
      const double r = rows[i].aor_deg - model_value(mj, rows[i]);
      cv2 += r * r;
    }
  }
  return std::sqrt(cv2 / static_cast<double>(rows.size()));
}

ErrorFigures figures_of(const Model& m, const FitSetup& s, const std::vector<Observation>& rows,
                        bool sd_given, const Folds& folds) {
  ErrorFigures e = fit_figures(m, s, rows, sd_given);
  e.cv_method = folds.method;
  e.cv_rmse_deg = cv_rmse(m, s, rows, folds);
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

}  // namespace repose::model::diagnosis_detail
