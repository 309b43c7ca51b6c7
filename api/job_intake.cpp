#include "api/job_intake.hpp"

#include "api/presets.hpp"
#include "api/query.hpp"
#include "service/jobs.hpp"
#include "spec/spec_hash.hpp"

namespace repose::api {

const ParamDoc& force_field() {
  static const ParamDoc p{.name = "force",
                          .type = ParamType::kBoolean,
                          .description = "queue even when an identical spec was posted before",
                          .fallback = false};
  return p;
}

const ParamDoc& warm_start_field() {
  static const ParamDoc p{
      .name = "warm_start",
      .type = ParamType::kBoolean,
      .description = "rotate on from the flowing state of the nearest finished warm-start job of "
                     "the same branch (the same spec but mu_s, mu_r, rpm and the stopping "
                     "fields) instead of from the bed at rest, skipping the spin-up; the result's "
                     "warm_start_job_id names that job. Without one the job starts cold",
      .fallback = false};
  return p;
}

ApiError spec_error(const spec::SpecError& e, const std::string& where) {
  if (e.missing) return missing_preset(where + e.field);
  if (e.unknown_field) return ApiError(400, "unknown_field", where + e.message, where + e.field);
  if (e.out_of_range) return ApiError(422, "out_of_range", where + e.message, where + e.field);
  return ApiError(400, "invalid_spec", where + e.message, where + e.field);
}

storage::NewJob new_job(const nlohmann::json& doc, double max_particle_steps,
                        const std::string& where) {
  // A job's preset is its fidelity label (fits never mix them), so even a resolved spec, which
  // needs none for its values, must name it.
  if (doc.is_object() && !doc.contains("preset")) throw missing_preset(where + "preset");
  engine::DrumSpec spec;
  if (auto error = spec::spec_from_json(doc, &spec)) throw spec_error(*error, where);
  service::check_cost(spec, max_particle_steps, where);
  service::NewJob job;
  job.request_json = doc.dump();
  job.spec_json = spec::spec_to_json(spec).dump();
  job.spec_hash = spec::spec_hash(spec);
  job.preset = doc.at("preset").get<std::string>();  // spec_from_json required it
  return job;
}

bool take_flag(nlohmann::json* body, const ParamDoc& flag) {
  bool value = flag.fallback.get<bool>();
  if (auto it = body->find(flag.name); it != body->end()) {
    if (!it->is_boolean())
      throw ApiError(400, "bad_request", flag.name + " must be true or false", flag.name);
    value = it->get<bool>();
    body->erase(flag.name);
  }
  return value;
}

}  // namespace repose::api
