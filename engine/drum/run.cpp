#include "engine/drum/run.hpp"

#include <chrono>
#include <optional>
#include <utility>

#include "engine/drum/bed_metrics.hpp"
#include "engine/drum/fill.hpp"
#include "engine/drum/fill_key.hpp"
#include "engine/drum/progress.hpp"
#include "engine/drum/rotate.hpp"
#include "engine/drum/settle.hpp"
#include "engine/drum/time_step.hpp"

namespace repose::engine {
namespace {

// What the settled bed is: its count, density, bulk density and fill, realised PSD.
void describe_bed(const DrumSpec& spec, DrumResult* res) {
  const SettledBed& bed = res->bed;
  res->n_particles = static_cast<std::int64_t>(bed.radius_m.size());
  res->particle_density_kg_m3 = bed.particle_density_kg_m3;
  const BedMetrics metrics = measure_bed(bed.position_m, bed.radius_m, bed.particle_density_kg_m3,
                                         0.5 * spec.drum_diameter_m, spec.drum_length_m);
  res->bulk_density_kg_m3 = metrics.bulk_density_kg_m3;
  res->fill_fraction = metrics.fill_fraction;
  const double fractions[3] = {0.10, 0.50, 0.90};
  for (int k = 0; k < 3; ++k)
    res->psd_d10_d50_d90_m[k] = volume_percentile_diameter(bed.radius_m, fractions[k]);
}

}  // namespace

DrumResult run_drum(const DrumSpec& spec, const RunControl& control) {
  DrumResult res;
  const std::optional<SizeDistribution> psd = spec_psd(spec, &res.error);
  res.status = psd ? RunStatus::kDone : RunStatus::kInvalid;
  res.dt_s = psd ? run_time_step(spec, *psd) : 0.0;
  if (!psd) return res;
  const double dt = res.dt_s;

  // 1. The settled bed: reused, or filled and settled now.
  const auto t_settle = std::chrono::steady_clock::now();
  if (control.settled_bed != nullptr) {
    if (control.settled_bed->fill_key != fill_key(spec)) {
      res.status = RunStatus::kInvalid;
      res.error = "the settled bed was made from other fill inputs (fill_key differs)";
      return res;
    }
    res.bed = *control.settled_bed;
  } else {
    SettleResult s = settle_bed(spec, control);
    if (s.status != RunStatus::kDone) {
      res.status = s.status;
      res.error = s.error;
      return res;
    }
    res.bed = std::move(s.bed);
    res.settle_steps = res.bed.settle_steps;
  }
  res.settle_wall_time_s = seconds_since(t_settle);
  describe_bed(spec, &res);

  // 2. Rotation.
  RotationResult rot = rotate_bed(spec, res.bed, *psd, dt, control);
  res.t_s = std::move(rot.t_s);
  res.aor_deg = std::move(rot.aor_deg);
  res.steps = rot.steps;
  res.sim_time_s = rot.sim_time_s;
  res.wall_time_s = rot.wall_time_s;
  res.status = rot.status;
  res.error = rot.error;
  if (rot.status == RunStatus::kCancelled) return res;
  res.particle_steps_per_s =
      res.wall_time_s > 0.0
          ? static_cast<double>(res.n_particles) * static_cast<double>(res.steps) / res.wall_time_s
          : 0.0;
  if (rot.status != RunStatus::kDone) return res;

  // 3. Statistics over the steady window.
  res.aor = aor_statistics(spec, res.t_s, res.aor_deg, rot.steady);
  return res;
}

}  // namespace repose::engine
