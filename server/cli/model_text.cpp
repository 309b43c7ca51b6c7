#include "server/cli/model_text.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "model/diagnosis_stats.hpp"

namespace repose::cli {

namespace {

// What chi2/dof says, in words: whether the form fits within the errors it was weighted with.
std::string chi2_meaning(const model::FitStats& s) {
  if (s.dof <= 0 || !std::isfinite(s.chi2_dof)) return "no dof left: nothing tests the form";
  const double p = model::chi2_sf(s.chi2, s.dof);
  std::ostringstream o;
  if (p < 1e-6) {
    o << "p < 1e-6: ";
  } else {
    o << std::setprecision(2) << "p " << p << ": ";
  }
  if (p >= 0.01) {
    o << "the form fits within the runs' stated errors";
  } else {
    o << "the residuals are " << std::setprecision(2) << std::sqrt(s.chi2_dof)
      << "x the stated errors, so the form misses an effect or the errors are too small "
         "(repose diagnose looks for the effect)";
  }
  return o.str();
}

}  // namespace

void print_model_text(std::ostream& o, const model::Model& m) {
  const auto names = model::parameter_names(m.form);
  const Eigen::VectorXd se = m.std_errors();
  const model::FitStats& s = m.stats;
  o << "form: " << model::describe(m.form) << "\n";
  o << std::setprecision(5);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    o << "  " << std::setw(8) << std::left << names[i] << std::right << std::setw(12) << m.params[k]
      << "  +/- " << se[k];
    if (m.fixed[i]) o << "  (fixed)";
    if (m.at_bound[i]) o << "  (at bound)";
    o << "\n";
  }
  o << "n " << s.n << ", dof " << s.dof << ", chi2/dof " << s.chi2_dof << ", rmse " << s.rmse_deg
    << " deg\n";
  o << "chi2/dof: " << chi2_meaning(s) << "\n";
  const model::Domain& d = m.domain;
  o << "domain: Fr [" << d.froude.lo << ", " << d.froude.hi << "], mu_s [" << d.mu_s.lo << ", "
    << d.mu_s.hi << "], mu_r [" << d.mu_r.lo << ", " << d.mu_r.hi << "]\n";
  o << s.message << "\n";
  if (!s.error_model.empty()) o << "errors: " << s.error_model << "\n";
  if (!m.rests_on.empty()) {
    o << "rests on:";
    for (const model::Basis& b : m.rests_on)
      o << " " << b.runs << " " << b.preset << " runs (" << b.role << ")";
    o << "\n";
  }
}

}  // namespace repose::cli
