#include "service/scale_up.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/drum/spec.hpp"

namespace repose::service {
namespace {

constexpr double kRatioTolerance = 0.02;

// The volume median of a spec's particles: its PSD table at 50 % (linear between points), scaled.
double spec_d50_m(const engine::DrumSpec& spec) {
  const auto points = spec.psd_points();
  for (std::size_t i = 1; i < points.size(); ++i) {
    const auto& a = points[i - 1];
    const auto& b = points[i];
    if (b.cumulative_volume >= 0.5 && b.cumulative_volume > a.cumulative_volume) {
      const double f = (0.5 - a.cumulative_volume) / (b.cumulative_volume - a.cumulative_volume);
      return spec.psd_scale * (a.diameter_m + std::clamp(f, 0.0, 1.0) * (b.diameter_m - a.diameter_m));
    }
  }
  return points.empty() ? 0.0 : spec.psd_scale * points.back().diameter_m;
}

double preset_d50_m(const std::string& preset) {
  static const auto table = [] {
    std::array<std::pair<std::string, double>, 8> t{};
    std::size_t i = 0;
    for (const std::string& name : engine::preset_names()) {
      engine::DrumSpec spec;
      if (i < t.size() && engine::preset_spec(name, &spec)) t[i++] = {name, spec_d50_m(spec)};
    }
    return t;
  }();
  for (const auto& [name, d50] : table)
    if (name == preset) return d50;
  for (const auto& [name, d50] : table)
    if (name == "paper") return d50;
  return 0.0;
}

}  // namespace

ScaleUpBasis scale_up_basis(const model::Model& m, const std::string& preset) {
  return {m.domain.drum_diameter_m, preset_d50_m(preset)};
}

std::optional<ScaleUp> scale_up(const ScaleUpBasis& basis, const model::Observation& q,
                                std::optional<double> particle_d50_m) {
  const model::Range& drums = basis.drum_diameter_m;
  const bool recorded = drums.hi > 0.0;
  const bool outside = recorded && !drums.contains(q.drum_diameter_m);
  if (!outside && !particle_d50_m) return std::nullopt;
  ScaleUp s;
  s.drum_outside = outside;
  s.model_drum_diameter_m =
      recorded ? std::clamp(q.drum_diameter_m, drums.lo, drums.hi) : q.drum_diameter_m;
  s.diameter_ratio = q.drum_diameter_m / s.model_drum_diameter_m;
  s.model_drum_rpm = model::rpm_from_froude(q.froude, s.model_drum_diameter_m);
  if (basis.particle_d50_m > 0.0) s.model_d_over_d50 = s.model_drum_diameter_m / basis.particle_d50_m;
  if (particle_d50_m && *particle_d50_m > 0.0) {
    s.d_over_d50 = q.drum_diameter_m / *particle_d50_m;
    if (basis.particle_d50_m > 0.0) {
      // Within 2 % of the runs' ratios counts as theirs (a d50 is rarely known better).
      const double lo = drums.lo / basis.particle_d50_m, hi = drums.hi / basis.particle_d50_m;
      s.d_over_d50_outside =
          recorded && (*s.d_over_d50 < lo * (1 - kRatioTolerance) ||
                       *s.d_over_d50 > hi * (1 + kRatioTolerance));
    }
  }
  return s;
}

const char* scale_up_warning(const ScaleUp& s) {
  if (s.drum_outside && s.d_over_d50_outside)
    return "extrapolated in drum_diameter_m and in d_over_d50: eq. 3 reads the drum only "
           "through Fr, so this AoR assumes Froude similarity (the same AoR at the same Fr and "
           "frictions in any drum) and that D/d50 does not matter, neither tested beyond the "
           "model's runs";
  if (s.drum_outside)
    return "extrapolated in drum_diameter_m: eq. 3 reads the drum only through Fr, so this AoR "
           "assumes Froude similarity (the same AoR at the same Fr and frictions in any drum), "
           "not tested beyond the model's drums";
  if (s.d_over_d50_outside)
    return "extrapolated in d_over_d50: the model's runs had another drum-to-particle ratio; "
           "this AoR assumes D/d50 does not matter at this Fr";
  return "";
}

}  // namespace repose::service
