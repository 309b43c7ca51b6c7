#include "model/effects.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

namespace repose::model {
namespace {

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// Mean over the rows of op(x, y).
template <class Op>
double mean_of(const std::vector<double>& x, const std::vector<double>& y, Op op) {
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += op(x[i], y[i]);
  return sum / static_cast<double>(x.size());
}

// A divisor must keep one sign and stay away from zero.
bool safe_divisor(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return (*lo > 0.0 || *hi < 0.0) && std::min(std::abs(*lo), std::abs(*hi)) > 1e-9;
}

EffectCandidate single(const std::string& x, double x0) {
  EffectCandidate c;
  c.term = "linear(" + x + ")";
  c.variables = {x};
  c.form_term = Term{"k_" + x, TermKind::kLinear, x, x0, "", 0.0, 0.0};
  return c;
}

}  // namespace

std::string expression(const EffectCandidate& c) {
  if (!c.adds_term) return c.free_parameter + " refit";
  Form f = base_form();
  const std::string base = describe(f);
  f.terms = {c.form_term};
  return describe(f).substr(base.size() + 1);
}

std::vector<std::string> varying_covariates(const MeasurementSet& set,
                                            const CandidateOptions& options,
                                            std::vector<std::string>* skipped_constant) {
  std::vector<std::string> names = {"mu_s", "mu_r", "drum_diameter_m"};
  names.insert(names.end(), set.covariates.begin(), set.covariates.end());
  const auto& only = options.only_covariates;
  for (const auto& want : only) {
    if (std::find(names.begin(), names.end(), want) == names.end())
      throw MeasurementError("covariate '" + want + "' is not a numeric column of the dataset");
  }
  std::vector<std::string> out;
  for (const auto& name : names) {
    if (!only.empty() && std::find(only.begin(), only.end(), name) == only.end()) continue;
    if (is_constant(set.values(name))) {
      if (!only.empty())
        throw MeasurementError("covariate '" + name +
                               "' is constant in the dataset, so it cannot carry an effect");
      if (skipped_constant) skipped_constant->push_back(name);
      continue;
    }
    out.push_back(name);
  }
  return out;
}

std::vector<EffectCandidate> generate_candidates(const MeasurementSet& set,
                                                 const CandidateOptions& options,
                                                 std::vector<std::string>* skipped_constant) {
  std::vector<EffectCandidate> out;
  const std::vector<std::string> vars = varying_covariates(set, options, skipped_constant);
  if (options.baseline_fixed) {
    EffectCandidate scale;
    scale.term = "scale";
    scale.adds_term = false;
    scale.free_parameter = "a";
    out.push_back(scale);
  }
  for (const auto& x : vars) out.push_back(single(x, mean(set.values(x))));

  const std::vector<double> fr = set.values("froude");
  if (!is_constant(fr)) {
    if (options.baseline_fixed) {
      EffectCandidate slope;
      slope.term = "slope(froude)";
      slope.variables = {"froude"};
      slope.adds_term = false;
      slope.free_parameter = "b";
      out.push_back(slope);
    }
    // A square needs three distinct speeds to differ from the linear speed factor.
    std::vector<double> distinct = fr;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    if (distinct.size() >= 3) {
      EffectCandidate sq;
      sq.term = "square(froude)";
      sq.variables = {"froude"};
      sq.form_term = Term{"k_froude_sq", TermKind::kSquare, "froude", mean(fr), "", 0.0, 0.0};
      out.push_back(sq);
    }
  }

  if (!options.compounds) return out;
  // Compounds of two covariates; the model's own friction variables are not covariates.
  std::vector<std::string> cov;
  for (const auto& x : vars)
    if (x != "mu_s" && x != "mu_r") cov.push_back(x);
  for (std::size_t i = 0; i < cov.size(); ++i) {
    for (std::size_t j = i + 1; j < cov.size(); ++j) {
      const std::string& x = cov[i];
      const std::string& y = cov[j];
      EffectCandidate p;
      p.term = "product(" + x + "," + y + ")";
      p.variables = {x, y};
      p.complexity = 2;
      p.form_term = Term{"k_" + x + "_times_" + y,
                         TermKind::kProduct,
                         x,
                         0.0,
                         y,
                         0.0,
                         mean_of(set.values(x), set.values(y), std::multiplies<>{})};
      out.push_back(p);
      for (int dir = 0; dir < 2; ++dir) {
        const std::string& num = dir == 0 ? x : y;
        const std::string& den = dir == 0 ? y : x;
        if (!safe_divisor(set.values(den))) continue;
        EffectCandidate r;
        r.term = "ratio(" + num + "," + den + ")";
        r.variables = {num, den};
        r.complexity = 2;
        r.form_term = Term{"k_" + num + "_over_" + den,
                           TermKind::kRatio,
                           num,
                           0.0,
                           den,
                           0.0,
                           mean_of(set.values(num), set.values(den), std::divides<>{})};
        out.push_back(r);
      }
    }
  }
  return out;
}

}  // namespace repose::model
