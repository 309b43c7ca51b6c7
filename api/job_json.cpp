#include "api/job_json.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>

namespace repose::api {
namespace {

// The float as the shortest decimal that reads back to it (0.1f is 0.1, not 0.100000001).
nlohmann::json short_floats(const std::vector<float>& values) {
  nlohmann::json out = nlohmann::json::array();
  char text[32];
  for (const float v : values) {
    const auto end = std::to_chars(text, text + sizeof text, v).ptr;
    out.push_back(std::strtod(std::string(text, end).c_str(), nullptr));
  }
  return out;
}

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json text_or_null(const std::string& s) {
  return s.empty() ? nlohmann::json(nullptr) : nlohmann::json(s);
}

}  // namespace

nlohmann::json result_to_json(const storage::ResultRecord& r) {
  nlohmann::json j = {{"id", r.id},
                      {"source", r.source},
                      {"preset", r.preset},
                      {"mu_s", r.mu_s},
                      {"mu_r", r.mu_r},
                      {"rpm", r.rpm},
                      {"drum_diameter_m", r.drum_diameter_m},
                      {"aor_mean_deg", r.aor_mean_deg},
                      {"aor_std_deg", r.aor_std_deg},
                      {"aor_sd_deg", optional_number(r.aor_sd_deg)},
                      {"steady_from_s", optional_number(r.steady_from_s)},
                      {"steady_to_s", optional_number(r.steady_to_s)},
                      {"steady", r.steady},
                      {"engine_version", r.engine_version},
                      {"contact_law", r.contact_law},
                      {"created_at", r.created_at}};
  j["job_id"] = r.job_id ? nlohmann::json(*r.job_id) : nlohmann::json(nullptr);
  j["n_particles"] = r.n_particles ? nlohmann::json(*r.n_particles) : nlohmann::json(nullptr);
  j["wall_time_s"] = optional_number(r.wall_time_s);
  j["particle_steps_per_s"] = optional_number(r.particle_steps_per_s);
  j["warm_start_job_id"] =
      r.warm_start_job_id ? nlohmann::json(*r.warm_start_job_id) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json job_to_json(const storage::JobRecord& job,
                           const std::optional<storage::ResultRecord>& result) {
  nlohmann::json j = {{"id", job.id},
                      {"status", std::string(names::name_of(job.status))},
                      {"preset", job.preset},
                      {"spec_hash", job.spec_hash},
                      {"progress", job.progress},
                      {"eta_s", optional_number(job.eta_s)},
                      {"phase", text_or_null(job.phase)},
                      {"current_aor_deg", optional_number(job.current_aor_deg)},
                      {"steady", job.steady},
                      {"attempts", job.attempts},
                      {"executor_ref", text_or_null(job.executor_ref)},
                      {"warm_start", job.warm_start},
                      {"cancel_requested", job.cancel_requested},
                      {"label", text_or_null(job.label)},
                      {"error", text_or_null(job.error)},
                      {"created_at", job.created_at},
                      {"started_at", text_or_null(job.started_at)},
                      {"finished_at", text_or_null(job.finished_at)},
                      {"updated_at", job.updated_at}};
  j["spec"] = nlohmann::json::parse(job.spec_json, nullptr, false);
  // The inputs that tell jobs of a sweep apart, without reading the whole spec.
  nlohmann::json inputs = nlohmann::json::object();
  if (j["spec"].is_object()) {
    for (const char* k : {"mu_s", "mu_r", "rpm", "drum_diameter_m", "seed"}) {
      if (j["spec"].contains(k)) inputs[k] = j["spec"][k];
    }
  }
  j["inputs"] = inputs;
  if (result) j["result"] = result_to_json(*result);
  return j;
}

nlohmann::json series_to_json(const storage::Series& series) {
  return {{"t_s", series.t_s}, {"aor_deg", series.aor_deg}};
}

nlohmann::json snapshot_to_json(const std::optional<storage::JobSnapshot>& snapshot) {
  const storage::JobSnapshot none;
  const storage::JobSnapshot& s = snapshot ? *snapshot : none;
  const auto known = [&](double v) {
    return optional_number(snapshot ? std::optional(v) : std::nullopt);
  };
  return {{"t_s", known(s.t_s)},
          {"drum_diameter_m", known(s.drum_diameter_m)},
          {"n_particles", s.size()},
          {"particles",
           {{"x_m", short_floats(s.x_m)},
            {"z_m", short_floats(s.z_m)},
            {"radius_m", short_floats(s.radius_m)},
            {"speed_m_s", short_floats(s.speed_m_s)}}}};
}

std::string series_to_csv(const storage::Series& series) {
  std::string out = "t_s,aor_deg\n";
  char line[64];
  for (std::size_t i = 0; i < series.t_s.size() && i < series.aor_deg.size(); ++i) {
    std::snprintf(line, sizeof line, "%.6g,%.6g\n", series.t_s[i], series.aor_deg[i]);
    out += line;
  }
  return out;
}

bool wants_csv(const std::string& accept) {
  return accept.find("text/csv") != std::string::npos;
}

}  // namespace repose::api
