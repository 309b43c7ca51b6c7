#include "engine/drum/time_step.hpp"

#include <cmath>
#include <optional>

#include "engine/contact/laws.hpp"
#include "engine/drum/fill.hpp"

namespace repose::engine {

double run_time_step(const DrumSpec& spec) {
  if (spec.dt_s > 0.0) return spec.dt_s;
  const std::optional<SizeDistribution> psd = spec_psd(spec);
  return psd ? run_time_step(spec, *psd) : 0.0;
}

double run_time_step(const DrumSpec& spec, const SizeDistribution& psd) {
  if (spec.dt_s > 0.0) return spec.dt_s;
  const double raw =
      spec.dt_rayleigh_fraction * rayleigh_time(psd.min_radius(), particle_density(spec),
                                                spec.shear_modulus_pa, spec.poisson_ratio);
  const double per_sample = std::ceil(spec.sample_interval_s / raw - 1e-9);
  return spec.sample_interval_s / per_sample;
}

double max_particle_steps(const DrumSpec& spec) {
  const double dt = run_time_step(spec);
  if (dt <= 0.0) return 0.0;
  const double rotate_s = spec.mode == AorMode::kFixed ? spec.duration_s : spec.max_duration_s;
  return static_cast<double>(estimated_particles(spec)) *
         std::ceil((spec.settle_max_s + rotate_s) / dt);
}

}  // namespace repose::engine
