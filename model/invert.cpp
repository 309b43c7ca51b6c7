#include "model/invert.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "model/predict.hpp"

namespace repose::model {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// chi2 of the measurements at one (mu_s, mu_r); `work` holds copies of the measurements.
class Chi2 {
 public:
  Chi2(const Model& model, std::span<const Observation> measured, bool model_uncertainty)
      : model_(model), work_(measured.begin(), measured.end()), model_unc_(model_uncertainty) {}

  double operator()(double mu_s, double mu_r) {
    double chi2 = 0.0;
    for (Observation& o : work_) {
      o.mu_s = mu_s;
      o.mu_r = mu_r;
      const Prediction p = predict(model_, o);
      double var = o.sd_deg * o.sd_deg;
      if (model_unc_ && std::isfinite(p.se_mean_deg)) var += p.se_mean_deg * p.se_mean_deg;
      const double r = o.aor_deg - p.aor_deg;
      chi2 += r * r / var;
    }
    return chi2;
  }

 private:
  const Model& model_;
  std::vector<Observation> work_;
  bool model_unc_;
};

// The mu_r scan of one mu_s: chi2 on a grid, its refined minimum.
struct Scan {
  double mu_s = 0.0;
  std::vector<double> chi2;
  double best_mu_r = 0.0;
  double best_chi2 = 0.0;
};

Scan scan_mu_s(Chi2& chi2, double mu_s, const Range& r, int steps) {
  Scan s;
  s.mu_s = mu_s;
  s.chi2.resize(static_cast<std::size_t>(steps) + 1);
  const double h = (r.hi - r.lo) / steps;
  std::size_t best = 0;
  for (int k = 0; k <= steps; ++k) {
    s.chi2[static_cast<std::size_t>(k)] = chi2(mu_s, r.lo + k * h);
    if (s.chi2[static_cast<std::size_t>(k)] < s.chi2[best]) best = static_cast<std::size_t>(k);
  }
  // Golden-section refinement around the best grid value.
  double lo = r.lo + h * (best > 0 ? static_cast<double>(best) - 1 : 0.0);
  double hi = r.lo + h * std::min<double>(static_cast<double>(best) + 1, steps);
  const double g = (std::sqrt(5.0) - 1) / 2;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = chi2(mu_s, x1), f2 = chi2(mu_s, x2);
  for (int it = 0; it < 40; ++it) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = chi2(mu_s, x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = chi2(mu_s, x2);
    }
  }
  s.best_mu_r = 0.5 * (lo + hi);
  s.best_chi2 = chi2(mu_s, s.best_mu_r);
  if (s.chi2[best] < s.best_chi2) {
    s.best_mu_r = r.lo + h * static_cast<double>(best);
    s.best_chi2 = s.chi2[best];
  }
  return s;
}

// Bisection for the mu_r where chi2 crosses thr between a (inside) and b (outside).
double crossing(Chi2& chi2, double mu_s, double a, double b, double thr) {
  for (int it = 0; it < 40; ++it) {
    const double m = 0.5 * (a + b);
    if (chi2(mu_s, m) <= thr)
      a = m;
    else
      b = m;
  }
  return 0.5 * (a + b);
}

// The consistent mu_r interval around the scan's best point, or nullopt when none.
std::optional<LocusPoint> interval(Chi2& chi2, const Scan& s, const Range& r, int steps,
                                   double thr) {
  if (s.best_chi2 > thr) return std::nullopt;
  const double h = (r.hi - r.lo) / steps;
  const long best = std::lround((s.best_mu_r - r.lo) / h);
  LocusPoint p;
  p.mu_s = s.mu_s;
  p.mu_r = s.best_mu_r;
  p.chi2 = s.best_chi2;
  long k = std::clamp(best, 0L, static_cast<long>(steps));
  while (k > 0 && s.chi2[static_cast<std::size_t>(k - 1)] <= thr) --k;
  const double in_lo = std::min(r.lo + h * k, s.best_mu_r);
  p.mu_r_lo = k == 0 && s.chi2[0] <= thr
                  ? r.lo
                  : crossing(chi2, s.mu_s, in_lo, std::max(r.lo, in_lo - h), thr);
  k = std::clamp(best, 0L, static_cast<long>(steps));
  while (k < steps && s.chi2[static_cast<std::size_t>(k + 1)] <= thr) ++k;
  const double in_hi = std::max(r.lo + h * k, s.best_mu_r);
  p.mu_r_hi = k == steps && s.chi2[static_cast<std::size_t>(steps)] <= thr
                  ? r.hi
                  : crossing(chi2, s.mu_s, in_hi, std::min(r.hi, in_hi + h), thr);
  return p;
}

bool reads_friction(const Form& form) {
  for (const Term& t : form.terms)
    if (t.x == "mu_s" || t.x == "mu_r" || t.y == "mu_s" || t.y == "mu_r") return true;
  return false;
}

std::string fixed_text(double v, int prec = 3) {
  std::ostringstream s;
  s.precision(prec);
  s << std::fixed << v;
  return s.str();
}

}  // namespace

Calibration calibrate(const Model& model, std::span<const Observation> measured,
                      const CalibrateOptions& opt) {
  if (measured.empty()) throw std::invalid_argument("calibrate: no measurements");
  for (std::size_t i = 0; i < measured.size(); ++i) {
    const Observation& o = measured[i];
    if (!std::isfinite(o.froude) || !std::isfinite(o.aor_deg) || !(o.sd_deg > 0) ||
        !std::isfinite(o.sd_deg))
      throw std::invalid_argument("calibrate: measurement " + std::to_string(i + 1) +
                                  " needs finite froude, aor_deg and sd_deg > 0");
  }
  if (!(opt.mu_s_range.hi > opt.mu_s_range.lo) || !(opt.mu_r_range.hi > opt.mu_r_range.lo) ||
      opt.mu_s_steps < 2 || opt.mu_r_steps < 2)
    throw std::invalid_argument("calibrate: empty search box or too few steps");
  Calibration cal;
  cal.n = measured.size();
  cal.separable = speed_separable(model.form);
  Chi2 chi2(model, measured, opt.include_model_uncertainty);

  std::vector<Scan> scans;
  scans.reserve(static_cast<std::size_t>(opt.mu_s_steps) + 1);
  cal.chi2_min = std::numeric_limits<double>::infinity();
  const double hs = (opt.mu_s_range.hi - opt.mu_s_range.lo) / opt.mu_s_steps;
  for (int i = 0; i <= opt.mu_s_steps; ++i) {
    scans.push_back(scan_mu_s(chi2, opt.mu_s_range.lo + i * hs, opt.mu_r_range, opt.mu_r_steps));
    cal.chi2_min = std::min(cal.chi2_min, scans.back().best_chi2);
  }
  const bool prior_in_box = opt.mu_s_range.contains(opt.prior_mu_s);
  std::optional<Scan> prior_scan;
  if (prior_in_box) {
    prior_scan = scan_mu_s(chi2, opt.prior_mu_s, opt.mu_r_range, opt.mu_r_steps);
    cal.chi2_min = std::min(cal.chi2_min, prior_scan->best_chi2);
  }
  const double thr = cal.chi2_min + kDeltaChi2One95;
  for (const Scan& s : scans)
    if (auto p = interval(chi2, s, opt.mu_r_range, opt.mu_r_steps, thr)) cal.locus.push_back(*p);

  // The identified combination: one (the friction factor) for a separable form.
  const int identified = cal.separable ? 1 : 2;
  cal.dof = static_cast<int>(cal.n) - identified;

  if (prior_scan) {
    if (auto p = interval(chi2, *prior_scan, opt.mu_r_range, opt.mu_r_steps, thr)) {
      cal.chosen = *p;
      cal.found = cal.prior_on_locus = true;
    }
  }
  if (!cal.found && !cal.locus.empty()) {
    const auto nearest = std::min_element(
        cal.locus.begin(), cal.locus.end(), [&](const LocusPoint& a, const LocusPoint& b) {
          return std::abs(a.mu_s - opt.prior_mu_s) < std::abs(b.mu_s - opt.prior_mu_s);
        });
    cal.chosen = *nearest;
    cal.found = true;
  }

  // Friction factor P from a weighted least-squares scale fit (base friction part only).
  const std::span<const double> ps(model.params.data(),
                                   static_cast<std::size_t>(model.params.size()));
  cal.friction_factor = cal.friction_factor_se = kNaN;
  if (cal.separable && !reads_friction(model.form)) {
    const double p_ref = friction_factor(ps, 0.8, 0.35);
    double swgy = 0.0, swgg = 0.0;
    for (const Observation& m : measured) {
      Observation o = m;
      o.mu_s = 0.8;
      o.mu_r = 0.35;
      const double g = evaluate(model.form, ps, o) / p_ref;
      const double w = 1.0 / (m.sd_deg * m.sd_deg);
      swgy += w * g * m.aor_deg;
      swgg += w * g * g;
    }
    cal.friction_factor = swgy / swgg;
    cal.friction_factor_se = 1.0 / std::sqrt(swgg);
    double plo = std::numeric_limits<double>::infinity(), phi = -plo;
    for (int i = 0; i <= opt.mu_s_steps; ++i)
      for (int k = 0; k <= opt.mu_r_steps; ++k) {
        const double v = friction_factor(
            ps, opt.mu_s_range.lo + i * hs,
            opt.mu_r_range.lo + k * (opt.mu_r_range.hi - opt.mu_r_range.lo) / opt.mu_r_steps);
        plo = std::min(plo, v);
        phi = std::max(phi, v);
      }
    cal.friction_factor_box = {plo, phi};
  }

  std::string text;
  if (cal.separable) {
    text =
        "The model is a product of a speed part and a friction part, so the ratio of AoR between "
        "speeds does not depend on (mu_s, mu_r): drum runs at several speeds constrain only the "
        "friction factor P(mu_s, mu_r) = 1 + f mu_s^2 (mu_r + c)/((mu_s^2 + e)(mu_r + d))";
    if (std::isfinite(cal.friction_factor))
      text += " (here P = " + fixed_text(cal.friction_factor) + " +/- " +
              fixed_text(cal.friction_factor_se) + ")";
    text +=
        ", never mu_s and mu_r separately. Every pair on the locus fits equally well; the chosen "
        "point follows only from the stated prior mu_s = " +
        fixed_text(opt.prior_mu_s, 2) +
        ". To separate them, measure one friction independently (e.g. mu_s from a shear test).";
  } else {
    text =
        "This model form couples speed and friction, so runs at several speeds can in principle "
        "separate mu_s and mu_r; the width of the locus shows how far these data do.";
  }
  if (!cal.found) text += " No (mu_s, mu_r) in the searched box is consistent with the data.";
  if (cal.dof > 0 && cal.chi2_min / cal.dof > 3.0)
    text += " The best chi2/dof is " + fixed_text(cal.chi2_min / cal.dof, 2) +
            ": the speed dependence of the data disagrees with the model.";
  if (cal.n < 2) text += " A single speed gives no check of the model's speed dependence.";
  cal.identifiability = text;
  if (cal.dof <= 0) {
    cal.warnings.push_back(
        "dof " + std::to_string(cal.dof) + ": " + std::to_string(cal.n) +
        (cal.n == 1 ? " measurement determines" : " measurements determine") +
        " the identified friction combination exactly, so chi2_min is 0 by construction and "
        "nothing tests the model or the stated aor_sd_deg; the locus's width comes from the "
        "stated error alone. Measure at more speeds (at least " +
        std::to_string(identified + 1) + ") to check the result.");
  }
  if (cal.dof > 0 && cal.chi2_min / cal.dof > 3.0) {
    cal.warnings.push_back("best chi2/dof " + fixed_text(cal.chi2_min / cal.dof, 2) +
                           " is above 3: the measurements' speed dependence disagrees with the "
                           "model, so the locus rests on a model that does not describe them.");
  }
  return cal;
}

}  // namespace repose::model
