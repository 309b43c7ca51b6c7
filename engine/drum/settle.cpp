#include "engine/drum/settle.hpp"

#include <cmath>
#include <optional>

#include "engine/dem_system.hpp"
#include "engine/drum/fill.hpp"
#include "engine/drum/fill_key.hpp"
#include "engine/drum/progress.hpp"
#include "engine/drum/setup.hpp"
#include "engine/drum/time_step.hpp"
#include "engine/spatial_sort.hpp"

namespace repose::engine {
namespace {

// The bed of a settled system, stored in cell order (z, then x, then y, cells 2 R_max wide from
// the drum's lower corner) so that neighbours are near in memory. This order is part of what a
// bed is: a run's sums follow it, so cached beds and results stay the same only if it does.
SettledBed bed_of(const DemSystem& sys, const DrumSpec& spec, const SizeDistribution& psd) {
  const Particles& p = sys.particles();
  const double radius = 0.5 * spec.drum_diameter_m;
  CellOrder order;
  order.lo = {-radius, -spec.drum_length_m, -radius};
  order.cell = 2.0 * psd.max_radius();
  order.axis = {2, 0, 1};
  order.cells = {kInfinity, kInfinity, kInfinity};
  order.radix = {4096.0, 4096.0};
  SettledBed bed;
  for (std::uint32_t i : cell_order(p.x, order)) {
    bed.position_m.push_back(p.x[i]);
    bed.radius_m.push_back(p.r[i]);
  }
  return bed;
}

// Settles the particles (radii, positions) of spec; `res` gets the bed, or why not.
void settle(const DrumSpec& spec, const RunControl& control, const SizeDistribution& psd,
            const std::vector<double>& radii, const std::vector<Vec3>& positions,
            SettleResult* res) {
  const double rho = particle_density(spec);
  DemSystem sys = drum_system(spec, 0.0, settling_contact_table(spec), positions, radii, rho, psd,
                              run_time_step(spec, psd), control.threads);
  // Free fall from the top of the drum lasts about sqrt(2 D / g); do not test before that.
  const double t_min = std::sqrt(2.0 * spec.drum_diameter_m / spec.gravity_m_s2);
  ProgressReporter progress(control, "settle", radii.size());
  const int check_every = 200;
  double ratio = 1e300;
  bool settled = false;
  while (sys.time() < spec.settle_max_s) {
    for (int k = 0; k < check_every; ++k) sys.step();
    if (control.cancelled()) {
      res->status = RunStatus::kCancelled;
      return;
    }
    if (!sys.healthy()) {
      res->status = RunStatus::kUnstable;
      res->error = "settling became unstable (non-finite state or a particle left the drum)";
      return;
    }
    if (progress.due()) {
      // At most what is left of settle_max_s, then the rotation, at this phase's rate.
      const double left =
          spec.settle_max_s - sys.time() + expected_rotation_end(spec, {}, 0.0, spec.spin_up_s);
      progress.send(RunProgress{}, sys.time(), left, sys.steps());
    }
    if (sys.time() < t_min) continue;
    const double elastic = sys.elastic_energy();
    // Translational energy only (MercuryDPM's getKineticEnergy() is translational too): the model
    // has no twisting friction, so a particle resting on one contact can spin about its normal
    // for ever; that spin moves nothing, but it kept the full ratio at ~1e-2 indefinitely.
    ratio = elastic > 0.0 ? sys.translational_kinetic_energy() / elastic : 1e300;
    if (ratio < spec.settle_energy_ratio) {
      settled = true;
      break;
    }
  }
  res->bed = bed_of(sys, spec, psd);
  res->bed.fill_key = fill_key(spec);
  res->bed.particle_density_kg_m3 = rho;
  res->bed.settle_time_s = sys.time();
  res->bed.settle_steps = sys.steps();
  res->bed.final_energy_ratio = ratio;
  res->bed.settled = settled;
}

}  // namespace

SettleResult settle_bed(const DrumSpec& spec, const RunControl& control) {
  SettleResult res;
  const std::optional<SizeDistribution> psd = spec_psd(spec, &res.error);
  res.status = psd ? RunStatus::kDone : RunStatus::kInvalid;
  if (!psd) return res;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> radii;
  std::vector<Vec3> positions;
  res.error = fill_drum(spec, *psd, &radii, &positions);
  if (res.error.empty()) {
    settle(spec, control, *psd, radii, positions, &res);
  } else {
    res.status = RunStatus::kInvalid;
  }
  res.wall_time_s = seconds_since(t0);
  return res;
}

}  // namespace repose::engine
