#include "model/fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/reference_models.hpp"

namespace repose::model {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Smallest eigenvalue of the unit-diagonal Fisher matrix below which the free parameters are
// taken as not determined by the data.
constexpr double kIllPosedEigen = 1e-10;

struct Problem {
  const Form& form;
  std::span<const Observation> data;
  std::vector<int> free;  // indices of free parameters
  Eigen::VectorXd lower, upper;
  const Prior* prior = nullptr;  // active prior or null
};

// Weighted residuals r = (y - m)/sd (data rows, then prior rows) and Jacobian J = dm/dp / sd
// over the free parameters. Returns the data-only chi-square.
double residuals(const Problem& pb, const Eigen::VectorXd& p, Eigen::VectorXd* r,
                 Eigen::MatrixXd* jac) {
  const std::size_t n = pb.data.size();
  const std::size_t nf = pb.free.size();
  std::size_t rows = n;
  if (pb.prior)
    for (int i : pb.free)
      if (pb.prior->sd[i] > 0 && std::isfinite(pb.prior->sd[i])) ++rows;
  r->resize(static_cast<Eigen::Index>(rows));
  if (jac) jac->setZero(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(nf));
  double grad[kMaxParams];
  const std::span<const double> ps(p.data(), static_cast<std::size_t>(p.size()));
  const std::span<double> gs(grad, static_cast<std::size_t>(p.size()));
  double chi2 = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Observation& o = pb.data[k];
    const double m = evaluate(pb.form, ps, o, jac ? gs : std::span<double>{});
    const double rk = (o.aor_deg - m) / o.sd_deg;
    (*r)[static_cast<Eigen::Index>(k)] = rk;
    chi2 += rk * rk;
    if (jac)
      for (std::size_t j = 0; j < nf; ++j)
        (*jac)(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) =
            grad[pb.free[j]] / o.sd_deg;
  }
  if (pb.prior) {
    Eigen::Index row = static_cast<Eigen::Index>(n);
    for (std::size_t j = 0; j < nf; ++j) {
      const int i = pb.free[j];
      const double sd = pb.prior->sd[i];
      if (!(sd > 0 && std::isfinite(sd))) continue;
      (*r)[row] = (pb.prior->mean[i] - p[i]) / sd;
      if (jac) (*jac)(row, static_cast<Eigen::Index>(j)) = 1.0 / sd;
      ++row;
    }
  }
  return chi2;
}

// Smallest eigenvalue of J'J normalised to unit diagonal (0 when a column is zero).
double min_scaled_eigen(const Eigen::MatrixXd& jtj) {
  const Eigen::VectorXd diag = jtj.diagonal();
  if ((diag.array() <= 0).any()) return 0.0;
  const Eigen::VectorXd s = diag.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = s.asDiagonal() * jtj * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(scaled, Eigen::EigenvaluesOnly);
  return es.eigenvalues().minCoeff();
}

struct LmResult {
  Eigen::VectorXd p;
  double chi2_data = 0.0;
  int iterations = 0;
  bool converged = false;
  Eigen::MatrixXd jtj;  // at the solution, free parameters (data + prior rows)
  Eigen::MatrixXd jtj_data;
};

LmResult levenberg_marquardt(const Problem& pb, Eigen::VectorXd p, int max_iterations) {
  const Eigen::Index nf = static_cast<Eigen::Index>(pb.free.size());
  Eigen::VectorXd r, r_try;
  Eigen::MatrixXd jac;
  LmResult out;
  residuals(pb, p, &r, &jac);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  for (int it = 0; it < max_iterations && nf > 0; ++it) {
    out.iterations = it + 1;
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const Eigen::VectorXd g = jac.transpose() * r;  // descent direction for the free parameters
    // Parameters on a bound with the descent direction pointing outside stay put this step.
    std::vector<bool> active(static_cast<std::size_t>(nf), false);
    for (Eigen::Index j = 0; j < nf; ++j) {
      const int i = pb.free[static_cast<std::size_t>(j)];
      active[static_cast<std::size_t>(j)] =
          (p[i] <= pb.lower[i] && g[j] < 0) || (p[i] >= pb.upper[i] && g[j] > 0);
    }
    bool accepted = false;
    double new_cost = cost;
    Eigen::VectorXd p_try;
    while (lambda < 1e16) {
      Eigen::MatrixXd a = jtj;
      Eigen::VectorXd rhs = g;
      for (Eigen::Index j = 0; j < nf; ++j) {
        a(j, j) += lambda * std::max(jtj(j, j), 1e-12);
        if (active[static_cast<std::size_t>(j)]) {
          a.row(j).setZero();
          a.col(j).setZero();
          a(j, j) = 1.0;
          rhs[j] = 0.0;
        }
      }
      const Eigen::VectorXd step = a.ldlt().solve(rhs);
      p_try = p;
      for (Eigen::Index j = 0; j < nf; ++j) {
        const int i = pb.free[static_cast<std::size_t>(j)];
        p_try[i] = std::clamp(p[i] + step[j], pb.lower[i], pb.upper[i]);
      }
      if (!p_try.allFinite()) {
        lambda *= 10;
        continue;
      }
      residuals(pb, p_try, &r_try, nullptr);
      new_cost = r_try.squaredNorm();
      if (std::isfinite(new_cost) && new_cost <= cost) {
        accepted = true;
        break;
      }
      lambda *= 10;
    }
    if (!accepted) {
      out.converged = true;  // no downhill step exists at any damping: a (constrained) minimum
      break;
    }
    const double rel = (cost - new_cost) / std::max(cost, 1e-300);
    const double step_norm = (p_try - p).norm() / (p.norm() + 1e-12);
    p = p_try;
    cost = new_cost;
    residuals(pb, p, &r, &jac);
    lambda = std::max(lambda / 10, 1e-12);
    if (rel < 1e-12 || step_norm < 1e-12) {
      out.converged = true;
      break;
    }
  }
  if (nf == 0) out.converged = true;
  out.chi2_data = residuals(pb, p, &r, &jac);
  out.jtj = jac.transpose() * jac;
  const Eigen::Index n = static_cast<Eigen::Index>(pb.data.size());
  out.jtj_data = jac.topRows(n).transpose() * jac.topRows(n);
  out.p = p;
  return out;
}

void check_inputs(const Form& form, std::span<const Observation> data) {
  if (const std::string why = validate(form); !why.empty())
    throw std::invalid_argument("invalid model form: " + why);
  if (data.empty()) throw std::invalid_argument("fit: no observations");
  for (std::size_t k = 0; k < data.size(); ++k) {
    const Observation& o = data[k];
    const std::string where = "observation " + std::to_string(k + 1) + ": ";
    if (!std::isfinite(o.froude) || !std::isfinite(o.mu_s) || !std::isfinite(o.mu_r) ||
        !std::isfinite(o.aor_deg))
      throw std::invalid_argument(where + "non-finite froude, mu_s, mu_r or aor_deg");
    if (!(o.sd_deg > 0) || !std::isfinite(o.sd_deg))
      throw std::invalid_argument(where + "sd_deg must be > 0 and finite");
  }
}

}  // namespace

Eigen::VectorXd default_start(const Form& form) {
  Eigen::VectorXd p = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(parameter_count(form)));
  p.head(kBaseParams) = paper_coefficients();
  return p;
}

void default_bounds(const Form& form, Eigen::VectorXd* lower, Eigen::VectorXd* upper) {
  const Eigen::Index np = static_cast<Eigen::Index>(parameter_count(form));
  lower->setConstant(np, -kInf);
  upper->setConstant(np, kInf);
  const double lo[kBaseParams] = {1e-9, -1.0, 0.0, 1e-6, 1e-9, 0.0};
  const double hi[kBaseParams] = {90.0, 20.0, 10.0, 10.0, 10.0, 50.0};
  for (std::size_t i = 0; i < kBaseParams; ++i) {
    (*lower)[static_cast<Eigen::Index>(i)] = lo[i];
    (*upper)[static_cast<Eigen::Index>(i)] = hi[i];
  }
}

Prior default_prior(const Form& form) {
  Prior prior;
  prior.name = "paper";
  prior.mean = default_start(form);
  prior.sd = Eigen::VectorXd::Ones(prior.mean.size());
  prior.sd.head(kBaseParams) = 0.25 * paper_coefficients().cwiseAbs();
  return prior;
}

Model fit(const Form& form, std::span<const Observation> data, const FitOptions& options) {
  check_inputs(form, data);
  const Eigen::Index np = static_cast<Eigen::Index>(parameter_count(form));
  auto check_size = [np](const Eigen::VectorXd& v, const char* what) {
    if (v.size() != np)
      throw std::invalid_argument(std::string("fit: ") + what + " has " + std::to_string(v.size()) +
                                  " entries, form has " + std::to_string(np) + " parameters");
  };
  Eigen::VectorXd start = options.start ? *options.start : default_start(form);
  check_size(start, "start");
  Problem pb{form, data, {}, {}, {}, nullptr};
  default_bounds(form, &pb.lower, &pb.upper);
  if (options.lower) pb.lower = *options.lower;
  if (options.upper) pb.upper = *options.upper;
  check_size(pb.lower, "lower bounds");
  check_size(pb.upper, "upper bounds");
  std::vector<bool> fixed(static_cast<std::size_t>(np), false);
  for (const std::string& name : options.fixed) {
    const int i = parameter_index(form, name);
    if (i < 0) throw std::invalid_argument("fit: unknown fixed parameter '" + name + "'");
    fixed[static_cast<std::size_t>(i)] = true;
  }
  for (Eigen::Index i = 0; i < np; ++i) {
    if (!fixed[static_cast<std::size_t>(i)]) {
      pb.free.push_back(static_cast<int>(i));
      start[i] = std::clamp(start[i], pb.lower[i], pb.upper[i]);
    }
  }
  const Prior prior = options.prior ? *options.prior : default_prior(form);
  check_size(prior.mean, "prior mean");
  check_size(prior.sd, "prior sd");

  const int nfree = static_cast<int>(pb.free.size());
  const int dof = static_cast<int>(data.size()) - nfree;
  if (options.prior_mode == PriorMode::kAlways) pb.prior = &prior;
  LmResult lm = levenberg_marquardt(pb, start, options.max_iterations);
  double min_eig = nfree > 0 ? min_scaled_eigen(lm.jtj_data) : 1.0;
  const bool ill_posed = dof <= 0 || min_eig < kIllPosedEigen;
  if (ill_posed && options.prior_mode == PriorMode::kAuto) {
    pb.prior = &prior;
    lm = levenberg_marquardt(pb, start, options.max_iterations);
  }

  Model m;
  m.name = options.model_name;
  m.form = form;
  m.params = lm.p;
  m.fixed = fixed;
  m.at_bound.assign(static_cast<std::size_t>(np), false);
  for (int i : pb.free)
    m.at_bound[static_cast<std::size_t>(i)] = lm.p[i] <= pb.lower[i] || lm.p[i] >= pb.upper[i];
  FitStats& s = m.stats;
  s.n = data.size();
  s.dof = dof;
  s.chi2 = lm.chi2_data;
  s.chi2_dof = dof > 0 ? lm.chi2_data / dof : std::numeric_limits<double>::quiet_NaN();
  s.weighted = options.sd_known;
  s.regularised = pb.prior != nullptr;
  s.prior = s.regularised ? prior.name : "";
  s.converged = lm.converged;
  s.iterations = lm.iterations;
  double ss = 0.0;
  const std::span<const double> ps(lm.p.data(), static_cast<std::size_t>(np));
  for (const Observation& o : data) {
    const double res = o.aor_deg - evaluate(form, ps, o);
    ss += res * res;
  }
  s.rmse_deg = std::sqrt(ss / static_cast<double>(data.size()));
  m.residual_sd_deg = dof > 0 ? std::sqrt(ss / dof) : s.rmse_deg;

  // Covariance of the free parameters from the curvature of the chi-square (prior included).
  m.covariance = Eigen::MatrixXd::Zero(np, np);
  Eigen::MatrixXd cov_free;
  bool singular = false;
  if (nfree > 0) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(lm.jtj);
    const Eigen::VectorXd ev = es.eigenvalues();
    singular = ev.minCoeff() <= ev.maxCoeff() * 1e-14;
    Eigen::VectorXd inv = ev;
    for (Eigen::Index k = 0; k < ev.size(); ++k)
      inv[k] = ev[k] > ev.maxCoeff() * 1e-14 ? 1.0 / ev[k] : kInf;
    cov_free = es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
    if (singular) cov_free.setConstant(kInf);
  }
  double scale = 1.0;
  if (std::isfinite(s.chi2_dof)) {
    if (!options.sd_known || (options.scale_stderr && s.chi2_dof > 1.0)) scale = s.chi2_dof;
  }
  s.stderr_scaled = scale != 1.0;
  for (int a = 0; a < nfree; ++a)
    for (int b = 0; b < nfree; ++b) m.covariance(pb.free[a], pb.free[b]) = scale * cov_free(a, b);

  std::string msg = lm.converged ? "converged" : "did not converge in the iteration limit";
  if (ill_posed) {
    msg += dof <= 0 ? "; fewer observations than free parameters"
                    : "; the data do not determine every free parameter";
    msg += s.regularised ? " (regularised toward prior '" + prior.name + "')"
                         : " (no prior: standard errors unreliable)";
  } else if (s.regularised) {
    msg += "; regularised toward prior '" + prior.name + "'";
  }
  if (singular) msg += "; covariance singular";
  if (s.stderr_scaled)
    msg += options.sd_known ? "; stderr scaled by sqrt(chi2/dof)"
                            : "; no sd given: unit weights, stderr from the residual scatter";
  s.message = msg;
  m.domain = domain_of(data);
  m.provenance = "chi-square fit of " + std::to_string(data.size()) + " observations";
  return m;
}

}  // namespace repose::model
