#include "spec/run_result.hpp"

#include <utility>

#include "engine/drum/fill.hpp"
#include "repose/version.hpp"
#include "spec/spec_json.hpp"

namespace repose::spec {
namespace {

using Json = nlohmann::json;

// The real-valued fields of RunSummary, by their key in the document (writer and reader alike).
constexpr std::pair<const char*, double RunSummary::*> kReals[] = {
    {"aor_mean_deg", &RunSummary::aor_mean_deg},
    {"aor_std_deg", &RunSummary::aor_std_deg},
    {"aor_sd_deg", &RunSummary::aor_sd_deg},
    {"steady_from_s", &RunSummary::steady_from_s},
    {"steady_to_s", &RunSummary::steady_to_s},
    {"wall_time_s", &RunSummary::wall_time_s},
    {"settle_wall_time_s", &RunSummary::settle_wall_time_s},
    {"particle_steps_per_s", &RunSummary::particle_steps_per_s},
};
constexpr const char* kStatus = "status";
constexpr const char* kError = "error";
constexpr const char* kSteady = "steady";
constexpr const char* kParticles = "n_particles";
constexpr const char* kEngineVersion = "engine_version";
constexpr const char* kWarmStart = "warm_start";
constexpr const char* kWarmFile = "file";

void write_summary(const RunSummary& s, Json* j) {
  (*j)[kStatus] = run_status_name(s.status);
  if (!s.error.empty()) (*j)[kError] = s.error;
  for (const auto& [key, member] : kReals) (*j)[key] = s.*member;
  (*j)[kSteady] = s.steady;
  (*j)[kParticles] = s.n_particles;
  (*j)[kEngineVersion] = s.engine_version;
}

// The requested PSD percentiles d10, d50, d90, from the completed volume CDF (linear in d between
// points); null when the spec's PSD is invalid.
Json requested_percentiles(const engine::DrumSpec& spec) {
  const std::optional<engine::SizeDistribution> psd = engine::spec_psd(spec);
  if (!psd) return nullptr;
  auto at = [&psd](double p) {
    const auto& d = psd->diameters();
    const auto& c = psd->cumulative();
    for (std::size_t i = 1; i < d.size(); ++i)
      if (c[i] >= p) return d[i - 1] + (p - c[i - 1]) / (c[i] - c[i - 1]) * (d[i] - d[i - 1]);
    return d.back();
  };
  return {at(0.1), at(0.5), at(0.9)};
}

}  // namespace

std::string_view run_status_name(engine::RunStatus status) {
  return names::name_of(status);
}

RunSummary run_summary(const engine::DrumResult& r) {
  RunSummary s;
  s.status = r.status;
  s.error = r.error;
  s.aor_mean_deg = r.aor.mean_deg;
  s.aor_std_deg = r.aor.std_deg;
  s.aor_sd_deg = r.aor.sem_deg;
  s.steady_from_s = r.aor.from_s;
  s.steady_to_s = r.aor.to_s;
  s.steady = r.aor.steady;
  s.n_particles = r.n_particles;
  s.wall_time_s = r.wall_time_s;
  s.settle_wall_time_s = r.settle_wall_time_s;
  s.particle_steps_per_s = r.particle_steps_per_s;
  s.engine_version = kVersion;
  return s;
}

Json run_result_to_json(const engine::DrumSpec& spec, const engine::DrumResult& r,
                        const engine::FlowState* warm, const std::string& warm_file) {
  Json j = {
      {"aor_tau_s", r.aor.tau_s},
      {"mode", names::name_of(spec.mode)},
      {"steps", r.steps},
      {"settle_steps", r.settle_steps},
      {"dt_s", r.dt_s},
      {"sim_time_s", r.sim_time_s},
      {"particle_density_kg_m3", r.particle_density_kg_m3},
      {"bulk_density_kg_m3", r.bulk_density_kg_m3},
      {"requested_bulk_density_kg_m3", spec.bulk_density_kg_m3},
      {"fill_fraction", r.fill_fraction},
      {"requested_fill_fraction", spec.fill_fraction},
      {"psd_d10_d50_d90_m",
       {r.psd_d10_d50_d90_m[0], r.psd_d10_d50_d90_m[1], r.psd_d10_d50_d90_m[2]}},
      {"requested_psd_d10_d50_d90_m", requested_percentiles(spec)},
      {"fill_key", r.bed.fill_key},
      {"bed_settled", r.bed.settled},
      {"bed_energy_ratio", r.bed.final_energy_ratio},
      {"bed_settle_time_s", r.bed.settle_time_s},
      {"spec", spec_to_json(spec)},
  };
  write_summary(run_summary(r), &j);
  if (warm) {
    j[kWarmStart] = {{kWarmFile, warm_file},
                     {"mu_s", warm->mu_s},
                     {"mu_r", warm->mu_r},
                     {"rpm", warm->rpm},
                     {"rotated_before_s", warm->rotation_time_s}};
  }
  return j;
}

std::optional<RunSummary> run_summary_from_json(const Json& doc) {
  if (!doc.is_object() || !doc.contains(kStatus) || !doc[kStatus].is_string()) return std::nullopt;
  const std::optional<engine::RunStatus> status =
      names::parse<engine::RunStatus>(doc[kStatus].get<std::string>());
  if (!status) return std::nullopt;
  RunSummary s;
  s.status = *status;
  s.error = doc.value(kError, "");
  for (const auto& [key, member] : kReals) s.*member = doc.value(key, 0.0);
  s.steady = doc.value(kSteady, false);
  s.n_particles = doc.value(kParticles, std::int64_t{0});
  s.engine_version = doc.value(kEngineVersion, "");
  if (const auto w = doc.find(kWarmStart); w != doc.end() && w->is_object())
    s.warm_start_file = w->value(kWarmFile, "");
  return s;
}

}  // namespace repose::spec
