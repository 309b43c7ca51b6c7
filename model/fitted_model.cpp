#include "model/fitted_model.hpp"

#include <algorithm>
#include <stdexcept>

namespace repose::model {

double Model::param(std::string_view pname) const {
  const int i = parameter_index(form, pname);
  if (i < 0 || i >= params.size())
    throw std::out_of_range("model has no parameter '" + std::string(pname) + "'");
  return params[i];
}

Domain domain_of(std::span<const Observation> data) {
  Domain d;
  if (data.empty()) return d;
  auto start = [](double v) { return Range{v, v}; };
  auto grow = [](Range& r, double v) {
    r.lo = std::min(r.lo, v);
    r.hi = std::max(r.hi, v);
  };
  d.froude = start(data[0].froude);
  d.mu_s = start(data[0].mu_s);
  d.mu_r = start(data[0].mu_r);
  d.drum_diameter_m = start(data[0].drum_diameter_m);
  for (const auto& [name, v] : data[0].covariates) d.covariates[name] = start(v);
  for (const Observation& o : data) {
    grow(d.froude, o.froude);
    grow(d.mu_s, o.mu_s);
    grow(d.mu_r, o.mu_r);
    grow(d.drum_diameter_m, o.drum_diameter_m);
    for (auto it = d.covariates.begin(); it != d.covariates.end();) {
      const auto found = o.covariates.find(it->first);
      if (found == o.covariates.end()) {
        it = d.covariates.erase(it);
      } else {
        grow(it->second, found->second);
        ++it;
      }
    }
  }
  return d;
}

}  // namespace repose::model
