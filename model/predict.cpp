#include "model/predict.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace repose::model {

std::vector<std::string> outside_domain_variables(const Model& model, const Observation& q) {
  const Domain& d = model.domain;
  std::vector<std::string> out;
  if (!d.froude.contains(q.froude)) out.emplace_back("froude");
  if (!d.mu_s.contains(q.mu_s)) out.emplace_back("mu_s");
  if (!d.mu_r.contains(q.mu_r)) out.emplace_back("mu_r");
  // A domain without a diameter (hi = 0) is from a model file that did not record one.
  if (d.drum_diameter_m.hi > 0 && !d.drum_diameter_m.contains(q.drum_diameter_m))
    out.emplace_back("drum_diameter_m");
  for (const std::string& v : extra_variables(model.form)) {
    const auto range = d.covariates.find(v);
    const auto value = variable(q, v);
    if (range == d.covariates.end() || !value) continue;
    if (!range->second.contains(*value)) out.push_back(v);
  }
  return out;
}

bool outside_domain(const Model& model, const Observation& q) {
  return !outside_domain_variables(model, q).empty();
}

Prediction predict(const Model& model, const Observation& q) {
  const std::size_t np = static_cast<std::size_t>(model.params.size());
  if (np > kMaxParams || model.covariance.rows() != model.params.size() ||
      model.covariance.cols() != model.params.size())
    throw std::invalid_argument("predict: model parameters and covariance do not match");
  double grad[kMaxParams];
  Prediction p;
  p.aor_deg = evaluate(model.form, std::span<const double>(model.params.data(), np), q,
                       std::span<double>(grad, np));
  double var = 0.0;
  const double* c = model.covariance.data();  // column-major, symmetric
  for (std::size_t j = 0; j < np; ++j) {
    double row = 0.0;
    for (std::size_t i = 0; i < np; ++i) row += c[j * np + i] * grad[i];
    var += grad[j] * row;
  }
  p.se_mean_deg = std::sqrt(std::max(var, 0.0));
  const double half_ci = kZ95 * p.se_mean_deg;
  const double half_pi = kZ95 * std::sqrt(p.se_mean_deg * p.se_mean_deg +
                                          model.residual_sd_deg * model.residual_sd_deg);
  p.ci95_deg = {p.aor_deg - half_ci, p.aor_deg + half_ci};
  p.pi95_deg = {p.aor_deg - half_pi, p.aor_deg + half_pi};
  p.outside_domain = outside_domain_variables(model, q);
  p.extrapolation = !p.outside_domain.empty();
  return p;
}

std::string physical_check(Prediction* p, double froude) {
  char text[160];
  if (!(froude < kCriticalFroude)) {
    std::snprintf(text, sizeof text,
                  "Froude number %.3g is at or above %.0f: the bed centrifuges and has no angle "
                  "of repose",
                  froude, kCriticalFroude);
    return text;
  }
  if (!(p->aor_deg > 0.0 && p->aor_deg < 90.0)) {
    std::snprintf(text, sizeof text,
                  "the model gives %.4g deg here, outside (0, 90): this query is too far outside "
                  "the fitted domain for the model to mean anything",
                  p->aor_deg);
    return text;
  }
  for (auto* interval : {&p->ci95_deg, &p->pi95_deg}) {
    (*interval)[0] = std::clamp((*interval)[0], 0.0, 90.0);
    (*interval)[1] = std::clamp((*interval)[1], 0.0, 90.0);
  }
  return {};
}

void predict_batch(const Model& model, std::span<const Observation> queries,
                   std::span<Prediction> out) {
  if (out.size() != queries.size())
    throw std::invalid_argument("predict_batch: output size differs from query count");
  for (std::size_t i = 0; i < queries.size(); ++i) out[i] = predict(model, queries[i]);
}

}  // namespace repose::model
