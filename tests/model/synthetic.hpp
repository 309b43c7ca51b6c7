// Synthetic drum results for the model tests: points of a design with AoR drawn from a known
// model plus Gaussian noise of a given sd. Deterministic for a given seed.
#pragma once

#include <random>
#include <vector>

#include "model/form.hpp"
#include "model/observation.hpp"

namespace repose::model::testing {

inline std::vector<Observation> synthesize(const Form& form, const Eigen::VectorXd& truth,
                                           std::vector<Observation> design, double sd,
                                           unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sd);
  for (Observation& o : design) {
    o.aor_deg = evaluate(form, std::span<const double>(truth.data(), truth.size()), o) + noise(rng);
    o.sd_deg = sd;
  }
  return design;
}

}  // namespace repose::model::testing
