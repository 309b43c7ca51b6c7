#include "server/cli/model_text.hpp"

#include <iomanip>

namespace repose::cli {

void print_model_text(std::ostream& o, const model::Model& m) {
  const auto names = model::parameter_names(m.form);
  const Eigen::VectorXd se = m.std_errors();
  const model::FitStats& s = m.stats;
  o << "form: " << model::describe(m.form) << "\n";
  o << std::setprecision(5);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    o << "  " << std::setw(8) << std::left << names[i] << std::right << std::setw(12)
              << m.params[k] << "  +/- " << se[k];
    if (m.fixed[i]) o << "  (fixed)";
    if (m.at_bound[i]) o << "  (at bound)";
    o << "\n";
  }
  o << "n " << s.n << ", dof " << s.dof << ", chi2/dof " << s.chi2_dof << ", rmse "
            << s.rmse_deg << " deg\n";
  const model::Domain& d = m.domain;
  o << "domain: Fr [" << d.froude.lo << ", " << d.froude.hi << "], mu_s [" << d.mu_s.lo
            << ", " << d.mu_s.hi << "], mu_r [" << d.mu_r.lo << ", " << d.mu_r.hi << "]\n";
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
