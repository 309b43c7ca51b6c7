#include "engine/drum_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "engine/aor.hpp"
#include "engine/bed_metrics.hpp"
#include "engine/contact/laws.hpp"
#include "engine/dem_system.hpp"
#include "engine/drum_setup.hpp"
#include "engine/fill.hpp"
#include "engine/fnv1a.hpp"
#include "engine/psd.hpp"

namespace repose::engine {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void append(std::string& key, const char* name, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s=%.17g;", name, v);
  key += buf;
}

struct SettleOutcome {
  SettledBed bed;
  bool cancelled = false;
  std::string error;  // non-empty: the run is invalid or unstable
  bool invalid = false;
};

// When the rotation is expected to end [s of rotation]: duration_s in fixed mode; in auto mode
// the end of the steady window, counted from the current steady stretch's onset when the series
// is steady, else from now (the soonest it can end), never past max_duration_s.
double expected_rotation_end(const DrumSpec& spec, const SteadyState& steady, double now_s) {
  if (spec.mode == AorMode::kFixed) return spec.duration_s;
  const double end = (steady.steady ? steady.from_s : now_s) + spec.steady_window_s;
  return std::min(spec.max_duration_s, std::max(now_s, end));
}

SettleOutcome settle(const DrumSpec& spec, const RunControl& control, const SizeDistribution& psd,
                     double dt) {
  SettleOutcome out;
  Random rng(spec.seed);
  const std::vector<double> radii = sample_radii(psd, target_solid_volume(spec), rng);
  if (static_cast<std::int64_t>(radii.size()) > spec.max_particles) {
    out.invalid = true;
    out.error = "the fill needs " + std::to_string(radii.size()) +
                " particles, more than max_particles = " + std::to_string(spec.max_particles);
    return out;
  }
  std::vector<Vec3> positions;
  const double radius = 0.5 * spec.drum_diameter_m;
  std::string err =
      insert_particles(radii, radius, spec.drum_length_m, spec.periodic_axial, rng, &positions);
  if (!err.empty()) {
    out.invalid = true;
    out.error = err;
    return out;
  }
  const double rho = particle_density(spec);
  ContactTable table = contact_table(spec, spec.settle_mu_s, spec.settle_mu_r);
  for (ContactParams* p : {&table.particle, &table.cylinder, &table.end_wall})
    p->gamma_t = std::max(p->gamma_t, p->gamma_n);
  DemSystem sys(walls_of(spec, 0.0), table, Vec3{0, 0, -spec.gravity_m_s2}, dt, skin_of(psd),
                control.threads);
  for (std::size_t i = 0; i < radii.size(); ++i) sys.add_particle(positions[i], radii[i], rho);
  sys.set_sort_interval(kSortInterval);
  sys.initialise();
  // Free fall from the top of the drum lasts about sqrt(2 D / g); do not test before that.
  const double t_min = std::sqrt(2.0 * spec.drum_diameter_m / spec.gravity_m_s2);
  const auto t0 = Clock::now();
  auto last_report = t0;
  const int check_every = 200;
  double ratio = 1e300;
  bool settled = false;
  while (sys.time() < spec.settle_max_s) {
    for (int k = 0; k < check_every; ++k) sys.step();
    if (control.cancel && control.cancel->load()) {
      out.cancelled = true;
      return out;
    }
    if (!sys.healthy()) {
      out.error = "settling became unstable (non-finite state or a particle left the drum)";
      return out;
    }
    if (control.on_progress && std::chrono::duration<double>(Clock::now() - last_report).count() >=
                                   control.progress_interval_wall_s) {
      last_report = Clock::now();
      RunProgress p;
      p.phase = "settle";
      p.sim_time_s = sys.time();
      p.fraction = 0.0;
      // At most what is left of settle_max_s, then the rotation, at this run's measured rate.
      const double rotate_s =
          spec.mode == AorMode::kFixed ? spec.duration_s : expected_rotation_end(spec, {}, 0.0);
      p.eta_s = (spec.settle_max_s - sys.time() + rotate_s) * seconds_since(t0) / sys.time();
      p.particle_steps_per_s = sys.steps() * static_cast<double>(radii.size()) / seconds_since(t0);
      control.on_progress(p);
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
  // Store the bed in spatial (cell) order so that neighbours are near in memory.
  const auto& p = sys.particles();
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  const double cell = 2.0 * psd.max_radius();
  auto cell_key = [&](std::size_t i) {
    const auto cz = static_cast<long>(std::floor((p.x[i].z + radius) / cell));
    const auto cx = static_cast<long>(std::floor((p.x[i].x + radius) / cell));
    const auto cy = static_cast<long>(std::floor((p.x[i].y + spec.drum_length_m) / cell));
    return (cz * 4096 + cx) * 4096 + cy;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cell_key(a) < cell_key(b); });
  out.bed.fill_key = fill_key(spec);
  out.bed.particle_density_kg_m3 = rho;
  out.bed.settle_time_s = sys.time();
  out.bed.settle_steps = sys.steps();
  out.bed.final_energy_ratio = ratio;
  out.bed.settled = settled;
  for (std::size_t i : order) {
    out.bed.position_m.push_back(p.x[i]);
    out.bed.radius_m.push_back(p.r[i]);
  }
  return out;
}

}  // namespace

std::string fill_key(const DrumSpec& s) {
  std::string key = "fill-v2;";
  append(key, "D", s.drum_diameter_m);
  append(key, "L", s.drum_length_m);
  append(key, "periodic", s.periodic_axial ? 1 : 0);
  append(key, "fill", s.fill_fraction);
  append(key, "bulk", s.bulk_density_kg_m3);
  append(key, "phi", s.packing_fraction);
  for (const PsdPoint& q : psd_of(s)) {
    append(key, "psd_d", q.diameter_m);
    append(key, "psd_p", q.cumulative_volume);
  }
  append(key, "scale", s.psd_scale);
  append(key, "seed", static_cast<double>(s.seed));
  append(key, "E", s.youngs_modulus_pa);
  append(key, "G", s.shear_modulus_pa);
  append(key, "nu", s.poisson_ratio);
  append(key, "conv", s.modulus_convention == ModulusConvention::kPhysical ? 1 : 0);
  append(key, "e", s.restitution);
  append(key, "gt", s.tangential_damping);
  append(key, "er", s.rolling_damping_kg_s);
  append(key, "cms", s.cylinder_mu_s);
  append(key, "cmr", s.cylinder_mu_r);
  append(key, "ems", s.end_wall_mu_s);
  append(key, "emr", s.end_wall_mu_r);
  append(key, "sms", s.settle_mu_s);
  append(key, "smr", s.settle_mu_r);
  append(key, "ser", s.settle_energy_ratio);
  append(key, "smax", s.settle_max_s);
  append(key, "g", s.gravity_m_s2);
  append(key, "dt", run_time_step(s));
  return fnv1a_hex(key);
}

std::int64_t estimated_particles(const DrumSpec& spec) {
  SizeDistribution psd;
  if (!SizeDistribution::build(psd_of(spec), spec.psd_scale, &psd).empty()) return 0;
  return static_cast<std::int64_t>(std::llround(target_solid_volume(spec) / psd.mean_volume()));
}

double run_time_step(const DrumSpec& spec) {
  if (spec.dt_s > 0.0) return spec.dt_s;
  SizeDistribution psd;
  if (!SizeDistribution::build(psd_of(spec), spec.psd_scale, &psd).empty()) return 0.0;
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

SettleResult settle_bed(const DrumSpec& spec, const RunControl& control) {
  SettleResult res;
  SizeDistribution psd;
  const std::string psd_error = SizeDistribution::build(psd_of(spec), spec.psd_scale, &psd);
  if (!psd_error.empty()) {
    res.status = RunStatus::kInvalid;
    res.error = "psd: " + psd_error;
    return res;
  }
  const auto t0 = Clock::now();
  SettleOutcome s = settle(spec, control, psd, run_time_step(spec));
  res.wall_time_s = seconds_since(t0);
  if (s.cancelled) {
    res.status = RunStatus::kCancelled;
  } else if (!s.error.empty()) {
    res.status = s.invalid ? RunStatus::kInvalid : RunStatus::kUnstable;
    res.error = s.error;
  } else {
    res.bed = std::move(s.bed);
  }
  return res;
}

DrumResult run_drum(const DrumSpec& spec, const RunControl& control) {
  DrumResult res;
  SizeDistribution psd;
  const std::string psd_error = SizeDistribution::build(psd_of(spec), spec.psd_scale, &psd);
  if (!psd_error.empty()) {
    res.status = RunStatus::kInvalid;
    res.error = "psd: " + psd_error;
    return res;
  }
  const double dt = run_time_step(spec);
  res.dt_s = dt;

  // 1. The settled bed: reused, or filled and settled now.
  const auto t_settle = Clock::now();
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
  const SettledBed& bed = res.bed;
  const std::size_t n = bed.radius_m.size();
  res.n_particles = static_cast<std::int64_t>(n);
  res.particle_density_kg_m3 = bed.particle_density_kg_m3;
  const double radius = 0.5 * spec.drum_diameter_m;
  const BedMetrics metrics = measure_bed(bed.position_m, bed.radius_m, bed.particle_density_kg_m3,
                                         radius, spec.drum_length_m);
  res.bulk_density_kg_m3 = metrics.bulk_density_kg_m3;
  res.fill_fraction = metrics.fill_fraction;
  res.psd_d10_d50_d90_m[0] = volume_percentile_diameter(bed.radius_m, 0.10);
  res.psd_d10_d50_d90_m[1] = volume_percentile_diameter(bed.radius_m, 0.50);
  res.psd_d10_d50_d90_m[2] = volume_percentile_diameter(bed.radius_m, 0.90);

  // 2. Rotation.
  const Vec3 gravity{0, 0, -spec.gravity_m_s2};
  DemSystem sys = rotating_system(spec, bed, psd, dt, control.threads);

  const int steps_per_sample = static_cast<int>(std::llround(spec.sample_interval_s / dt));
  const bool fixed = spec.mode == AorMode::kFixed;
  const double t_end = fixed ? spec.duration_s : spec.max_duration_s;
  const int samples_max = static_cast<int>(std::llround(t_end / spec.sample_interval_s));
  const int window = std::max(2, static_cast<int>(std::llround(1.0 / spec.sample_interval_s)));
  const auto t0 = Clock::now();
  auto last_report = t0;
  auto last_snapshot_t = -1e300;
  SteadyState steady;
  double fraction = 0.0;  // reported progress; never goes back
  auto emit_snapshot = [&]() {
    if (!control.on_snapshot || control.snapshot_interval_s <= 0.0) return;
    if (sys.time() - last_snapshot_t < control.snapshot_interval_s - 0.5 * dt) return;
    last_snapshot_t = sys.time();
    ParticleSnapshot snap;
    snap.time_s = sys.time();
    snap.position_m = &sys.particles().x;
    snap.velocity_m_s = &sys.particles().v;
    snap.angular_velocity_rad_s = &sys.particles().w;
    snap.radius_m = &sys.particles().r;
    control.on_snapshot(snap);
  };
  emit_snapshot();
  bool done = false;
  for (int sample = 1; sample <= samples_max && !done; ++sample) {
    for (int k = 0; k < steps_per_sample; ++k) {
      sys.step();
      if ((k & 63) != 63) continue;
      if (control.cancel && control.cancel->load()) {
        res.status = RunStatus::kCancelled;
        res.steps = sys.steps();
        res.sim_time_s = sys.time();
        res.wall_time_s = seconds_since(t0);
        return res;
      }
      if (control.on_progress &&
          std::chrono::duration<double>(Clock::now() - last_report).count() >=
              control.progress_interval_wall_s) {
        last_report = Clock::now();
        RunProgress p;
        p.phase = "rotate";
        p.sim_time_s = sys.time();
        const double wall = seconds_since(t0);
        const double t_expected = expected_rotation_end(spec, steady, sys.time());
        fraction = std::max(fraction, std::min(1.0, sys.time() / t_expected));
        p.fraction = fraction;
        // Wall seconds per simulated second, measured on this run so far.
        p.eta_s = sys.time() > 0.0 ? (t_expected - sys.time()) * wall / sys.time() : 0.0;
        p.current_aor_deg = res.aor_deg.empty() ? 0.0 : res.aor_deg.back();
        p.steady = steady.steady && steady.to_s - steady.from_s >= 1.0;
        p.steady_from_s = steady.from_s;
        p.particle_steps_per_s = sys.steps() * static_cast<double>(n) / wall;
        control.on_progress(p);
      }
    }
    if (!sys.healthy()) {
      res.status = RunStatus::kUnstable;
      res.error = "unstable at t = " + std::to_string(sys.time()) +
                  " s: a non-finite state or a particle left the drum";
      break;
    }
    const double t = sample * spec.sample_interval_s;
    res.t_s.push_back(t);
    res.aor_deg.push_back(aor_from_centre_of_mass(sys.centre_of_mass(), gravity) * 180.0 / M_PI);
    emit_snapshot();
    steady = find_steady(res.t_s, res.aor_deg, window);
    if (!fixed && steady.steady && steady.to_s - steady.from_s >= spec.steady_window_s - 1e-9)
      done = true;
  }
  res.steps = sys.steps();
  res.sim_time_s = sys.time();
  res.wall_time_s = seconds_since(t0);
  res.particle_steps_per_s =
      res.wall_time_s > 0.0 ? static_cast<double>(n) * res.steps / res.wall_time_s : 0.0;
  if (res.status != RunStatus::kDone) return res;

  // 3. Statistics over the steady window.
  if (fixed) {
    res.aor.from_s = spec.stats_from_s;
    res.aor.to_s = spec.duration_s;
    window_stats(res.t_s, res.aor_deg, res.aor.from_s, res.aor.to_s, &res.aor.mean_deg,
                 &res.aor.std_deg);
    res.aor.steady = steady.steady && steady.from_s <= spec.stats_from_s + 1e-9;
  } else if (done) {
    res.aor = {steady.mean, steady.std, steady.from_s, steady.to_s, true};
  } else {
    // Never steady for a whole window: report the last window, flagged as not steady.
    res.aor.to_s = res.t_s.empty() ? 0.0 : res.t_s.back();
    res.aor.from_s = std::max(0.0, res.aor.to_s - spec.steady_window_s);
    window_stats(res.t_s, res.aor_deg, res.aor.from_s, res.aor.to_s, &res.aor.mean_deg,
                 &res.aor.std_deg);
    res.aor.steady = false;
  }
  return res;
}

}  // namespace repose::engine
