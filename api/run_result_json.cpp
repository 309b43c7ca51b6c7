#include "api/run_result_json.hpp"

#include "api/spec_json.hpp"
#include "engine/drum/fill.hpp"
#include "repose/version.hpp"

namespace repose::api {

std::string_view run_status_name(engine::RunStatus status) {
  return names::name_of(status);
}

nlohmann::json run_result_to_json(const engine::DrumSpec& spec, const engine::DrumResult& r) {
  // The requested PSD percentiles, from the completed volume CDF (linear in d between points).
  nlohmann::json requested_psd = nullptr;
  if (const std::optional<engine::SizeDistribution> psd = engine::spec_psd(spec)) {
    auto at = [&psd](double p) {
      const auto& d = psd->diameters();
      const auto& c = psd->cumulative();
      for (std::size_t i = 1; i < d.size(); ++i)
        if (c[i] >= p) return d[i - 1] + (p - c[i - 1]) / (c[i] - c[i - 1]) * (d[i] - d[i - 1]);
      return d.back();
    };
    requested_psd = {at(0.1), at(0.5), at(0.9)};
  }
  nlohmann::json j = {
      {"status", run_status_name(r.status)},
      {"aor_mean_deg", r.aor.mean_deg},
      {"aor_std_deg", r.aor.std_deg},
      {"aor_sd_deg", r.aor.sem_deg},
      {"aor_tau_s", r.aor.tau_s},
      {"steady_from_s", r.aor.from_s},
      {"steady_to_s", r.aor.to_s},
      {"steady", r.aor.steady},
      {"mode", names::name_of(spec.mode)},
      {"n_particles", r.n_particles},
      {"steps", r.steps},
      {"settle_steps", r.settle_steps},
      {"dt_s", r.dt_s},
      {"sim_time_s", r.sim_time_s},
      {"wall_time_s", r.wall_time_s},
      {"settle_wall_time_s", r.settle_wall_time_s},
      {"particle_steps_per_s", r.particle_steps_per_s},
      {"particle_density_kg_m3", r.particle_density_kg_m3},
      {"bulk_density_kg_m3", r.bulk_density_kg_m3},
      {"requested_bulk_density_kg_m3", spec.bulk_density_kg_m3},
      {"fill_fraction", r.fill_fraction},
      {"requested_fill_fraction", spec.fill_fraction},
      {"psd_d10_d50_d90_m",
       {r.psd_d10_d50_d90_m[0], r.psd_d10_d50_d90_m[1], r.psd_d10_d50_d90_m[2]}},
      {"requested_psd_d10_d50_d90_m", requested_psd},
      {"engine_version", kVersion},
      {"fill_key", r.bed.fill_key},
      {"bed_settled", r.bed.settled},
      {"bed_energy_ratio", r.bed.final_energy_ratio},
      {"bed_settle_time_s", r.bed.settle_time_s},
      {"spec", spec_to_json(spec)},
  };
  if (!r.error.empty()) j["error"] = r.error;
  return j;
}

}  // namespace repose::api
