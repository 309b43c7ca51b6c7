#include "model/coupling.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace repose::model {
namespace {

double coupling_mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

template <class Op>
double coupling_mean_of(const std::vector<double>& x, const std::vector<double>& y, Op op) {
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += op(x[i], y[i]);
  return sum / static_cast<double>(x.size());
}

std::string shift_text(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

EffectCandidate coupling(std::string term, std::vector<std::string> variables, Term form_term,
                         int complexity) {
  EffectCandidate c;
  c.term = std::move(term);
  c.variables = std::move(variables);
  c.form_term = std::move(form_term);
  c.complexity = complexity;
  return c;
}

// The speed slope as a function of the friction coefficient m.
void speed_by(const std::string& m, const std::vector<double>& fr, const std::vector<double>& mu,
              bool hinges, std::vector<EffectCandidate>* out) {
  const std::string f = "froude";
  const double fr0 = coupling_mean(fr), mu0 = coupling_mean(mu);
  out->push_back(coupling("product(froude," + m + ")", {f, m},
                          Term{"k_froude_times_" + m, TermKind::kProduct, f, 0.0, m, 0.0,
                               coupling_mean_of(fr, mu, [](double x, double y) { return x * y; })},
                          2));
  out->push_back(coupling(
      "interaction(froude," + m + ")", {f, m},
      Term{"k_froude_by_" + m, TermKind::kProduct, f, fr0, m, mu0,
           coupling_mean_of(fr, mu, [&](double x, double y) { return (x - fr0) * (y - mu0); })},
      2));
  const double mu_min = *std::min_element(mu.begin(), mu.end());
  for (double s : kCouplingRatioShifts) {
    if (!(mu_min + s > 1e-9)) continue;  // the divisor must stay positive
    const std::string shifted = s == 0.0 ? m : m + "+" + shift_text(s);
    const std::string coef =
        "k_froude_over_" + m + (s == 0.0 ? std::string() : "_plus_" + shift_text(s));
    out->push_back(
        coupling("ratio(froude," + shifted + ")", {f, m},
                 Term{coef, TermKind::kRatio, f, 0.0, m, -s,
                      coupling_mean_of(fr, mu, [s](double x, double y) { return x / (y + s); })},
                 2));
  }
  if (!hinges || distinct_count(mu) < 3) return;
  for (bool above : {true, false}) {
    EffectCandidate h = coupling(
        std::string(above ? "hinge(" : "hinge_below(") + m + ")*froude", {f, m},
        Term{"k_froude_" + m + (above ? "_hinge" : "_hinge_below"),
             above ? TermKind::kHingeProduct : TermKind::kHingeBelowProduct, m, 0.0, f, fr0, 0.0},
        3);
    h.knees = hinge_knees(mu, above);
    if (h.knees.empty()) continue;
    h.form_term.x0 = h.knees[h.knees.size() / 2];
    out->push_back(std::move(h));
  }
}

}  // namespace

std::vector<EffectCandidate> coupling_candidates(const MeasurementSet& set,
                                                 const std::vector<std::string>& varying,
                                                 const CandidateOptions& options) {
  std::vector<EffectCandidate> out;
  const std::vector<double> fr = set.values("froude");
  if (distinct_count(fr) < 2) return out;
  std::vector<std::string> frictions;
  for (const char* m : {"mu_s", "mu_r"})
    if (std::find(varying.begin(), varying.end(), m) != varying.end()) frictions.push_back(m);
  if (frictions.empty()) return out;
  for (const std::string& m : frictions) speed_by(m, fr, set.values(m), options.hinges, &out);
  std::vector<std::string> vars = {"froude"};
  vars.insert(vars.end(), frictions.begin(), frictions.end());
  out.push_back(coupling("friction_slope(froude)", vars,
                         Term{"k_friction_froude", TermKind::kFrictionSlope, "froude",
                              coupling_mean(fr), "", 0.0, 0.0},
                         2));
  return out;
}

}  // namespace repose::model
