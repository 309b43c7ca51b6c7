#include "server/executor/job_result.hpp"

#include <nlohmann/json.hpp>

#include "engine/contact/model.hpp"
#include "spec/spec_json.hpp"
#include "storage/flow_store.hpp"

namespace repose::server {

std::string job_spec_document(const storage::JobRecord& job) {
  nlohmann::json doc = nlohmann::json::parse(job.spec_json, nullptr, false);
  if (!doc.is_object()) return job.spec_json;
  engine::DrumSpec resolved;
  if (const auto error = spec::spec_from_json(doc, &resolved); error && error->missing)
    doc["preset"] = job.preset;
  return doc.dump();
}

std::optional<std::string> parse_job_spec(const storage::JobRecord& job, engine::DrumSpec* spec) {
  const auto doc = nlohmann::json::parse(job_spec_document(job), nullptr, false);
  if (doc.is_discarded()) return std::string("stored spec is not valid JSON");
  if (auto error = spec::spec_from_json(doc, spec)) {
    return "invalid spec: " + error->field + ": " + error->message;
  }
  return std::nullopt;
}

storage::ResultRecord job_result(const storage::JobRecord& job, const engine::DrumSpec& spec,
                                 const spec::RunSummary& run) {
  storage::ResultRecord r;
  r.source = "engine";
  r.preset = job.preset;
  r.mu_s = spec.mu_s;
  r.mu_r = spec.mu_r;
  r.rpm = spec.rpm;
  r.drum_diameter_m = spec.drum_diameter_m;
  r.aor_mean_deg = run.aor_mean_deg;
  r.aor_std_deg = run.aor_std_deg;
  r.aor_sd_deg = run.aor_sd_deg;
  r.steady_from_s = run.steady_from_s;
  r.steady_to_s = run.steady_to_s;
  r.steady = run.steady;
  r.n_particles = run.n_particles;
  r.wall_time_s = run.wall_time_s + run.settle_wall_time_s;
  r.particle_steps_per_s = run.particle_steps_per_s;
  if (!run.warm_start_file.empty())
    r.warm_start_job_id = storage::FlowStore::job_of_file(run.warm_start_file);
  r.engine_version = run.engine_version;
  r.contact_law = engine::contact_law_label();
  r.spec_json = job.spec_json;
  return r;
}

}  // namespace repose::server
