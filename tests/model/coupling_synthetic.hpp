// Generated results shaped like a simulation study (docs/data/study.csv): n runs at 5..30 rpm in
// the paper's 0.14 m drum, with mu_s and mu_r over 0.05..1 and, as the study's adaptive design
// does, a third of the runs with mu_s near 0.05 and a third with mu_r near 0.05; a few runs at the
// grid speeds 5, 10, 20, 30 rpm; each run's scatter 0.1..0.3 deg (stated as aor_sd_deg). Truth:
// eq. 3 with the paper's printed coefficients, or with a speed slope that depends on one friction
// coefficient m, b(m) = 0.82 (1 + size (0.55 - m) / 0.45): steeper for a low-friction bed. That
// coupling is additive inside the speed factor, so it is none of the candidate terms exactly.
// Deterministic per seed.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "model/measurements.hpp"
#include "model/observation.hpp"

namespace repose::model::testing {

enum class Coupling { kNone, kMuS, kMuR };

struct StudySpec {
  std::size_t n = 56;
  std::uint64_t seed = 1;
  Coupling coupling = Coupling::kNone;
  double size = 0.4;  // relative change of the speed slope from m = 0.55 to m = 0.1
};

inline MeasurementColumns make_study_set(const StudySpec& spec) {
  std::mt19937_64 rng(spec.seed * 6151 + 29);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> z(0.0, 1.0);
  MeasurementColumns c;
  c.numeric_names = {"rpm", "mu_s", "mu_r", "aor_deg", "aor_sd_deg"};
  c.numeric.assign(c.numeric_names.size(), {});
  const double grid_rpm[] = {5.0, 10.0, 20.0, 30.0};
  for (std::size_t i = 0; i < spec.n; ++i) {
    const double rpm = i % 8 == 0 ? grid_rpm[(i / 8) % 4] : 5.0 + 25.0 * std::sqrt(u(rng));
    double mu_s = 0.05 + 0.95 * u(rng), mu_r = 0.05 + 0.95 * u(rng);
    if (i % 3 == 1) mu_s = 0.05 + 0.03 * u(rng);
    if (i % 3 == 2) mu_r = 0.05 + 0.03 * u(rng);
    const double fr = froude_from_rpm(rpm, kPaperDrumDiameterM);
    double b = 0.82;
    if (spec.coupling == Coupling::kMuS) b *= 1.0 + spec.size * (0.55 - mu_s) / 0.45;
    if (spec.coupling == Coupling::kMuR) b *= 1.0 + spec.size * (0.55 - mu_r) / 0.45;
    const double s2 = mu_s * mu_s;
    const double fric = 1.0 + 1.37 * s2 * (mu_r + 0.11) / ((s2 + 0.02) * (mu_r + 0.35));
    const double sd = 0.1 + 0.2 * u(rng);
    const double aor = 19.07 * (1.0 + b * fr) * fric + sd * z(rng);
    const double row[] = {rpm, mu_s, mu_r, aor, sd};
    for (std::size_t k = 0; k < c.numeric.size(); ++k) c.numeric[k].push_back(row[k]);
  }
  return c;
}

}  // namespace repose::model::testing
