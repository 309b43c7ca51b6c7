#include "api/result_identity.hpp"

#include <charconv>
#include <limits>

#include "service/job_intake.hpp"
#include "engine/fnv1a.hpp"
#include "repose/version.hpp"

namespace repose::api {

std::string identity_csv_cells(const storage::ResultRecord& r) {
  std::string out;
  if (r.seed) out += std::to_string(*r.seed);
  out += ',';
  if (r.job_warm_start) out += *r.job_warm_start ? "true" : "false";
  out += ',';
  if (r.job_id && !r.spec_json.empty()) out += engine::fnv1a_hex(r.spec_json);
  out += ',';
  out += r.engine_version;
  return out;
}

RestoredRun restore_run(const std::string& preset, const model::RowIdentity& identity,
                        storage::ResultRecord result) {
  RestoredRun out;
  std::int64_t seed = 0;
  const auto [end, ec] =
      std::from_chars(identity.seed.data(), identity.seed.data() + identity.seed.size(), seed);
  if (ec != std::errc() || end != identity.seed.data() + identity.seed.size()) {
    out.why_not = "its seed '" + identity.seed + "' is not an integer";
    return out;
  }
  if (identity.warm_start != "true" && identity.warm_start != "false") {
    out.why_not = "its warm_start '" + identity.warm_start + "' is not true or false";
    return out;
  }
  if (!identity.rpm) {
    out.why_not = "it has no rpm column (a Froude number does not give the rpm exactly)";
    return out;
  }
  const nlohmann::json doc = {{"preset", preset},
                              {"mu_s", result.mu_s},
                              {"mu_r", result.mu_r},
                              {"rpm", *identity.rpm},
                              {"drum_diameter_m", result.drum_diameter_m},
                              {"seed", seed}};
  storage::NewJob job;
  try {
    job = service::new_job(doc, std::numeric_limits<double>::infinity());
  } catch (const service::Error& e) {
    out.why_not = "its spec is not valid here: " + e.message();
    return out;
  }
  if (job.spec_hash != identity.spec_hash) {
    out.why_not = identity.engine_version != kVersion
                      ? "it was computed by engine " + identity.engine_version +
                            " and this server runs " + kVersion
                      : "its spec resolves to another hash here: it had fields beyond the "
                        "preset, the inputs and the seed, or the preset has changed";
    return out;
  }
  job.warm_start = identity.warm_start == "true";
  result.rpm = *identity.rpm;
  result.engine_version = identity.engine_version;
  result.spec_json = job.spec_json;
  out.run = storage::JobQueue::Restored{std::move(job), std::move(result)};
  return out;
}

}  // namespace repose::api
