#include "model/fill_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>
#include <vector>

#include "model/diagnosis_stats.hpp"

namespace repose::model {
namespace {

struct Run {
  double aor_deg, var_deg2;
};

// Cochran's Q of the groups with a between-fill variance s2 added to every run's own variance.
double cochran_q(const std::vector<std::vector<Run>>& groups, double s2) {
  double q = 0.0;
  for (const auto& g : groups) {
    double sw = 0.0, swx = 0.0;
    for (const Run& r : g) {
      sw += 1.0 / (r.var_deg2 + s2);
      swx += r.aor_deg / (r.var_deg2 + s2);
    }
    const double mean = swx / sw;
    for (const Run& r : g) q += (r.aor_deg - mean) * (r.aor_deg - mean) / (r.var_deg2 + s2);
  }
  return q;
}

}  // namespace

FillError fill_error(std::span<const Observation> data) {
  std::map<std::tuple<double, double, double, double>, std::vector<Run>> by_inputs;
  for (const Observation& o : data) {
    by_inputs[{o.mu_s, o.mu_r, o.froude, o.drum_diameter_m}].push_back(
        {o.aor_deg, o.sd_deg * o.sd_deg});
  }
  std::vector<std::vector<Run>> groups;
  FillError e;
  double spread = 0.0;  // the largest squared deviation: an upper end for the search
  for (auto& [inputs, runs] : by_inputs) {
    if (runs.size() < 2) continue;
    e.runs += static_cast<int>(runs.size());
    for (const Run& a : runs)
      for (const Run& b : runs) spread = std::max(spread, std::pow(a.aor_deg - b.aor_deg, 2));
    groups.push_back(std::move(runs));
  }
  e.groups = static_cast<int>(groups.size());
  e.dof = e.runs - e.groups;
  if (e.dof < 1) {
    e.in_words = "each run's own error (aor_sd_deg): no replicate runs to compare it with";
    return e;
  }
  e.chi2 = cochran_q(groups, 0.0);
  e.p_value = chi2_sf(e.chi2, e.dof);
  if (e.chi2 > e.dof) {  // Q falls as s2 grows: bisect for Q(s2) = dof
    double lo = 0.0, hi = spread + 1e-12;
    for (int i = 0; i < 200 && hi - lo > 1e-14; ++i) {
      const double mid = 0.5 * (lo + hi);
      (cochran_q(groups, mid) > e.dof ? lo : hi) = mid;
    }
    e.fill_sd_deg = std::sqrt(0.5 * (lo + hi));
  }
  e.applied = e.p_value < kFillErrorAlpha;
  char figures[160];
  std::snprintf(figures, sizeof figures,
                "%d replicate groups (%d runs) scatter with chi-square %.3g on %d dof (p = %.2g) "
                "against their own errors",
                e.groups, e.runs, e.chi2, e.dof, e.p_value);
  char fill[96];
  std::snprintf(fill, sizeof fill, "a fill-to-fill sd of %.3g deg", e.fill_sd_deg);
  e.in_words = e.applied ? std::string("each run's own error plus a fill component: ") + figures +
                               ", so " + fill + " is added in quadrature to every run's error"
                         : std::string("each run's own error (aor_sd_deg): ") + figures +
                               ", which they explain";
  return e;
}

Model fit_with_fill_error(const Form& form, std::span<const Observation> data,
                          const FitOptions& options) {
  const FillError e = fill_error(data);
  std::vector<Observation> widened(data.begin(), data.end());
  if (e.applied) {
    for (Observation& o : widened) o.sd_deg = std::hypot(o.sd_deg, e.fill_sd_deg);
  }
  Model m = fit(form, widened, options);
  m.stats.fill_sd_deg = e.applied ? e.fill_sd_deg : 0.0;
  m.stats.error_model = e.in_words;
  return m;
}

}  // namespace repose::model
