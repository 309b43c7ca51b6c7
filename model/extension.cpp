#include "model/extension.hpp"

#include <algorithm>
#include <stdexcept>

namespace repose::model {

Model carry_extension(const Model& base_fit, const Model& extended) {
  if (!base_fit.form.terms.empty())
    throw std::invalid_argument("carry_extension: the new fit must be of the base form");
  if (extended.form.terms.empty())
    throw std::invalid_argument("carry_extension: '" + extended.name + "' has no extra terms");
  const auto n = static_cast<Eigen::Index>(parameter_count(extended.form));
  const auto nb = static_cast<Eigen::Index>(kBaseParams);
  if (extended.params.size() != n || base_fit.params.size() != nb)
    throw std::invalid_argument("carry_extension: parameter counts do not match the forms");

  Model out = extended;
  out.params.head(nb) = base_fit.params;
  out.covariance = Eigen::MatrixXd::Zero(n, n);
  out.covariance.topLeftCorner(nb, nb) = base_fit.covariance;
  if (extended.covariance.rows() == n && extended.covariance.cols() == n)
    out.covariance.bottomRightCorner(n - nb, n - nb) =
        extended.covariance.bottomRightCorner(n - nb, n - nb);
  out.fixed.assign(static_cast<std::size_t>(n), true);
  out.at_bound.assign(static_cast<std::size_t>(n), false);
  for (std::size_t i = 0; i < kBaseParams; ++i) {
    if (i < base_fit.fixed.size()) out.fixed[i] = base_fit.fixed[i];
    if (i < base_fit.at_bound.size()) out.at_bound[i] = base_fit.at_bound[i];
  }
  out.domain = base_fit.domain;
  for (const auto& [name, range] : extended.domain.covariates) out.domain.covariates[name] = range;
  out.stats = base_fit.stats;
  out.residual_sd_deg = std::max(base_fit.residual_sd_deg, extended.residual_sd_deg);
  out.provenance = base_fit.provenance + "; the terms of '" + extended.name + "' (" +
                   describe(extended.form) + ") carried over with their fitted coefficients";
  return out;
}

bool reads_only_results(const Form& form) {
  for (const std::string& v : extra_variables(form))
    if (!is_builtin_variable(v)) return false;
  return true;
}

}  // namespace repose::model
