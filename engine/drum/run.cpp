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

// What the bed a run starts from is: its count, density, bulk density and fill, realised PSD.
void describe_bed(const DrumSpec& spec, const std::vector<Vec3>& x, const std::vector<double>& r,
                  double density, DrumResult* res) {
  res->n_particles = static_cast<std::int64_t>(r.size());
  res->particle_density_kg_m3 = density;
  const BedMetrics metrics =
      measure_bed(x, r, density, 0.5 * spec.drum_diameter_m, spec.drum_length_m);
  res->bulk_density_kg_m3 = metrics.bulk_density_kg_m3;
  res->fill_fraction = metrics.fill_fraction;
  const double fractions[3] = {0.10, 0.50, 0.90};
  for (int k = 0; k < 3; ++k)
    res->psd_d10_d50_d90_m[k] = volume_percentile_diameter(r, fractions[k]);
}

// The flowing state a finished rotation leaves, for a later warm start.
FlowState flow_end(const DrumSpec& spec, const DrumResult& res, const RunControl& control,
                   DemState state) {
  FlowState f;
  f.fill_key = fill_key(spec);
  f.particle_density_kg_m3 = res.particle_density_kg_m3;
  f.mu_s = spec.mu_s;
  f.mu_r = spec.mu_r;
  f.rpm = spec.rpm;
  f.rotation_time_s =
      res.sim_time_s + (control.flow_start ? control.flow_start->rotation_time_s : 0.0);
  f.dem = std::move(state);
  return f;
}

}  // namespace

DrumResult run_drum(const DrumSpec& spec, const RunControl& control) {
  DrumResult res;
  const std::optional<SizeDistribution> psd = spec_psd(spec, &res.error);
  res.status = psd ? RunStatus::kDone : RunStatus::kInvalid;
  res.dt_s = psd ? run_time_step(spec, *psd) : 0.0;
  if (!psd) return res;
  const double dt = res.dt_s;

  // 1. The settled bed: reused, or filled and settled now; or, warm, the flowing state.
  const auto t_settle = std::chrono::steady_clock::now();
  if (const FlowState* flow = control.flow_start; flow != nullptr) {
    std::string fault = state_error(flow->dem);
    if (fault.empty() && flow->fill_key != fill_key(spec))
      fault = "the flowing state was made from other fill inputs (fill_key differs)";
    if (!fault.empty()) {
      res.status = RunStatus::kInvalid;
      res.error = "warm start: " + fault;
      return res;
    }
    res.warm_start = true;
    describe_bed(spec, flow->dem.position_m, flow->dem.radius_m, flow->particle_density_kg_m3,
                 &res);
  } else if (control.settled_bed != nullptr) {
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
  if (!res.warm_start)
    describe_bed(spec, res.bed.position_m, res.bed.radius_m, res.bed.particle_density_kg_m3, &res);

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
  res.flow_end = flow_end(spec, res, control, std::move(rot.final_state));
  return res;
}

}  // namespace repose::engine
