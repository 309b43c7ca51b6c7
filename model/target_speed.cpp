#include "model/target_speed.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "model/predict.hpp"

namespace repose::model {
namespace {

// v with `decimals` digits after the point, as the messages write speeds, angles and Froude
// numbers.
std::string fixed(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

}  // namespace

SpeedSolution rpm_for_target(const Model& model, const Observation& at, double target_aor_deg,
                             bool allow_extrapolation) {
  if (!std::isfinite(target_aor_deg))
    throw std::invalid_argument("rpm_for_target: target_aor_deg must be finite");
  if (!(at.drum_diameter_m > 0))
    throw std::invalid_argument("rpm_for_target: drum_diameter_m must be > 0");
  SpeedSolution s;
  const double fr_lo = allow_extrapolation ? 0.0 : model.domain.froude.lo;
  const double fr_hi = allow_extrapolation ? 0.999 : model.domain.froude.hi;
  s.rpm_range = {rpm_from_froude(fr_lo, at.drum_diameter_m),
                 rpm_from_froude(fr_hi, at.drum_diameter_m)};
  const std::span<const double> ps(model.params.data(),
                                   static_cast<std::size_t>(model.params.size()));
  Observation o = at;
  auto aor = [&](double fr) {
    o.froude = fr;
    return evaluate(model.form, ps, o);
  };
  constexpr int kSteps = 400;
  std::vector<double> v(kSteps + 1);
  const double h = (fr_hi - fr_lo) / kSteps;
  for (int k = 0; k <= kSteps; ++k) v[static_cast<std::size_t>(k)] = aor(fr_lo + k * h);
  s.aor_range_deg = {*std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end())};
  for (int k = 0; k < kSteps; ++k) {
    const double d0 = v[static_cast<std::size_t>(k)] - target_aor_deg;
    const double d1 = v[static_cast<std::size_t>(k) + 1] - target_aor_deg;
    if (d0 == 0.0 || (d0 < 0) != (d1 < 0)) {
      double a = fr_lo + k * h, b = a + h;
      for (int it = 0; it < 60 && d0 != 0.0; ++it) {
        const double m = 0.5 * (a + b);
        if ((aor(m) - target_aor_deg < 0) == (d0 < 0))
          a = m;
        else
          b = m;
      }
      s.froude = d0 == 0.0 ? a : 0.5 * (a + b);
      s.rpm = rpm_from_froude(s.froude, at.drum_diameter_m);
      s.reachable = true;
      o.froude = s.froude;
      s.extrapolation = outside_domain(model, o);
      s.message = s.extrapolation ? "reachable by extrapolation: outside the fitted domain (Fr " +
                                        fixed(model.domain.froude.lo, 3) + " to " +
                                        fixed(model.domain.froude.hi, 3) + ", drum " +
                                        fixed(model.domain.drum_diameter_m.lo, 3) + " to " +
                                        fixed(model.domain.drum_diameter_m.hi, 3) + " m)"
                                  : "reachable";
      return s;
    }
  }
  s.message = "unreachable: at these frictions the model gives " + fixed(s.aor_range_deg.lo, 2) +
              " to " + fixed(s.aor_range_deg.hi, 2) + " deg for " + fixed(s.rpm_range.lo, 1) +
              " to " + fixed(s.rpm_range.hi, 1) + " rpm";
  return s;
}

}  // namespace repose::model
