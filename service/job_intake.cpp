#include "service/job_intake.hpp"

#include "engine/drum/spec.hpp"
#include "spec/presets.hpp"
#include "spec/spec_hash.hpp"

namespace repose::service {

Error spec_refusal(const spec::SpecError& e, const std::string& where) {
  if (e.missing) return Error(ErrorKind::kMissingPreset, where + e.message, where + e.field);
  if (e.unknown_field) return Error(ErrorKind::kUnknownField, where + e.message, where + e.field);
  if (e.out_of_range) return Error(ErrorKind::kOutOfRange, where + e.message, where + e.field);
  return Error(ErrorKind::kInvalidSpec, where + e.message, where + e.field);
}

NewJob new_job(const nlohmann::json& doc, double max_particle_steps, const std::string& where) {
  // A job's preset is its fidelity label (fits never mix them), so even a resolved spec, which
  // needs none for its values, must name it.
  if (doc.is_object() && !doc.contains("preset")) {
    throw Error(ErrorKind::kMissingPreset, spec::missing_preset_message(where + "preset"),
                where + "preset");
  }
  engine::DrumSpec spec;
  if (auto error = spec::spec_from_json(doc, &spec)) throw spec_refusal(*error, where);
  check_cost(spec, max_particle_steps, where);
  NewJob job;
  job.request_json = doc.dump();
  job.spec_json = spec::spec_to_json(spec).dump();
  job.spec_hash = spec::spec_hash(spec);
  job.preset = doc.at("preset").get<std::string>();  // spec_from_json required it
  return job;
}

}  // namespace repose::service
