// Sweep designs over (Fr, mu_s, mu_r): the paper's full grid, space-filling designs (Sobol,
// Latin hypercube) of a given size, and an adaptive step proposing the next points where the
// current model's prediction variance is largest. Points are Observations with aor_deg unset.
// Pure functions (a seed makes random designs reproducible); thread-safe.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "model/fitted_model.hpp"
#include "model/observation.hpp"

namespace repose::model {

// The box sampled by space-filling and adaptive designs: rpm (converted to Fr with the diameter),
// mu_s, mu_r. Default: the paper's ranges, 5..30 rpm and 0.05..1 for both frictions.
struct DesignBox {
  double rpm_lo = 5.0, rpm_hi = 30.0;
  double mu_s_lo = 0.05, mu_s_hi = 1.0;
  double mu_r_lo = 0.05, mu_r_hi = 1.0;
  double drum_diameter_m = kPaperDrumDiameterM;
};

// The paper's 4 x 20 x 20 grid: rpm 5, 10, 20, 30 and mu_s, mu_r = 0.05, 0.10, ..., 1.00.
std::vector<Observation> paper_grid(double drum_diameter_m = kPaperDrumDiameterM);

// The first n points of a 3-D Sobol sequence (skipping the origin), scaled to the box; rpm is
// sampled uniformly. With seed != 0 a random digital shift (Cranley-Patterson, per bit) is added.
std::vector<Observation> sobol_design(std::size_t n, const DesignBox& box = {},
                                      std::uint64_t seed = 0);

// A Latin hypercube of n points (one per stratum in each dimension), randomised by the seed.
std::vector<Observation> latin_hypercube(std::size_t n, const DesignBox& box = {},
                                         std::uint64_t seed = 1);

// Greedy D-optimal-style adaptive step: from `candidates` pick k points one by one, each time the
// one with the largest prediction variance g' C g under the model's covariance, then update C as if
// that point had been measured with sd `noise_sd_deg` (rank-one update), so the k points spread.
// Returns the chosen points in order (fewer if candidates run out).
std::vector<Observation> adaptive_next(const Model& model, std::span<const Observation> candidates,
                                       std::size_t k, double noise_sd_deg);

}  // namespace repose::model
