#include "model/effects.hpp"

#include "model/coupling.hpp"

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

EffectCandidate square(const std::string& x, double x0) {
  EffectCandidate c;
  c.term = "square(" + x + ")";
  c.variables = {x};
  c.form_term = Term{"k_" + x + "_sq", TermKind::kSquare, x, x0, "", 0.0, 0.0};
  return c;
}

// The p-quantile of sorted values, interpolated linearly between order statistics.
double quantile(const std::vector<double>& sorted, double p) {
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

// A hinge (above = true) or its mirror in x, its knee profiled over hinge_knees().
EffectCandidate hinge(const std::string& x, const std::vector<double>& values, bool above) {
  EffectCandidate c;
  c.term = std::string(above ? "hinge(" : "hinge_below(") + x + ")";
  c.variables = {x};
  c.complexity = 2;
  c.form_term = Term{"k_" + x + (above ? "_hinge" : "_hinge_below"),
                     above ? TermKind::kHinge : TermKind::kHingeBelow,
                     x,
                     0.0,
                     "",
                     0.0,
                     0.0};
  c.knees = hinge_knees(values, above);
  if (!c.knees.empty()) c.form_term.x0 = c.knees[c.knees.size() / 2];
  return c;
}

}  // namespace

std::vector<double> hinge_knees(std::vector<double> values, bool above) {
  std::sort(values.begin(), values.end());
  std::vector<double> knees;
  for (int decile = 1; decile <= 9; ++decile) {
    const double x0 = quantile(values, 0.1 * decile);
    const auto active = above ? values.end() - std::upper_bound(values.begin(), values.end(), x0)
                              : std::lower_bound(values.begin(), values.end(), x0) - values.begin();
    if (active < 2) continue;
    if (knees.empty() || x0 > knees.back()) knees.push_back(x0);
  }
  return knees;
}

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
  if (options.scale_held) {
    EffectCandidate scale;
    scale.term = "scale";
    scale.adds_term = false;
    scale.free_parameter = "a";
    out.push_back(scale);
  }
  for (const auto& x : vars) out.push_back(single(x, mean(set.values(x))));

  const std::vector<double> fr = set.values("froude");
  if (!is_constant(fr)) {
    if (options.slope_held) {
      EffectCandidate slope;
      slope.term = "slope(froude)";
      slope.variables = {"froude"};
      slope.adds_term = false;
      slope.free_parameter = "b";
      out.push_back(slope);
    }
    // A square needs three distinct speeds to differ from the linear speed factor.
    if (distinct_count(fr) >= 3) out.push_back(square("froude", mean(fr)));
  }
  for (const auto& x : vars)
    if (distinct_count(set.values(x)) >= 3) out.push_back(square(x, mean(set.values(x))));

  // Compounds of two covariates; the model's own friction variables are not covariates.
  std::vector<std::string> cov;
  if (options.compounds)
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
  if (options.hinges) {
    std::vector<std::string> hinge_vars = vars;
    if (!is_constant(fr)) hinge_vars.insert(hinge_vars.begin(), "froude");
    for (const auto& x : hinge_vars) {
      const std::vector<double> values = set.values(x);
      if (distinct_count(values) < 3) continue;
      for (bool above : {true, false}) {
        EffectCandidate h = hinge(x, values, above);
        if (!h.knees.empty()) out.push_back(std::move(h));
      }
    }
  }
  if (options.couplings) {
    std::vector<EffectCandidate> more = coupling_candidates(set, vars, options);
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

}  // namespace repose::model
