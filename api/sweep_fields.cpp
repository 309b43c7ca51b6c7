#include "api/sweep_fields.hpp"

#include <string>

#include "api/job_intake.hpp"
#include "api/json_schema.hpp"
#include "api/spec_schema.hpp"
#include "quantities/input_ranges.hpp"
#include "service/sweeps.hpp"

namespace repose::api {

const ParamDoc& sweep_n_field() {
  static const ParamDoc p{.name = "n",
                          .type = ParamType::kInteger,
                          .description = "points to draw (not for paper-grid)",
                          .min = 1,
                          .max = static_cast<double>(service::kMaxSweepJobs)};
  return p;
}
const ParamDoc& sweep_seed_field() {
  static const ParamDoc p{.name = "seed",
                          .type = ParamType::kInteger,
                          .description = "seed of the design's sampler",
                          .min = 0,
                          .max = 1e18,
                          .fallback = 1};
  return p;
}

const std::vector<BoxField>& box_fields() {
  static const std::vector<BoxField> fields = [] {
    const model::DesignBox d;
    auto field = [&d](const char* name, double lo, double hi, double model::DesignBox::*m) {
      return BoxField{
          {.name = name, .type = ParamType::kNumber, .min = lo, .max = hi, .fallback = d.*m}, m};
    };
    using B = model::DesignBox;
    using namespace quantities;
    return std::vector<BoxField>{field("rpm_lo", kRpm.lo, kRpm.hi, &B::rpm_lo),
                                 field("rpm_hi", kRpm.lo, kRpm.hi, &B::rpm_hi),
                                 field("mu_s_lo", kMuS.lo, kMuS.hi, &B::mu_s_lo),
                                 field("mu_s_hi", kMuS.lo, kMuS.hi, &B::mu_s_hi),
                                 field("mu_r_lo", kMuR.lo, kMuR.hi, &B::mu_r_lo),
                                 field("mu_r_hi", kMuR.lo, kMuR.hi, &B::mu_r_hi)};
  }();
  return fields;
}

nlohmann::json sweep_body_schema() {
  using namespace schema;
  const Json spec = spec_json_schema();
  auto values = [&spec](const char* key) {
    Json s = array(spec["properties"][key]);
    s["minItems"] = 1;
    return s;
  };
  Json grid = object({{"mu_s", values("mu_s")}, {"mu_r", values("mu_r")}, {"rpm", values("rpm")}});
  grid["description"] = "every combination becomes a job, at most " +
                        std::to_string(service::kMaxSweepJobs) + " in all";
  Json point = object({{"mu_s", spec["properties"]["mu_s"]},
                       {"mu_r", spec["properties"]["mu_r"]},
                       {"rpm", spec["properties"]["rpm"]}});
  Json points = array(point, "each point becomes a job, in this order; at most " +
                                 std::to_string(service::kMaxSweepJobs));
  points["minItems"] = 1;
  std::vector<ParamDoc> box;
  for (const BoxField& f : box_fields()) box.push_back(f.doc);
  const Json by_design = {
      {"if", {{"properties", {{"design", {{"const", service::design_kinds()[0]}}}}}}},
      {"else", {{"required", {sweep_n_field().name}}}}};
  return {
      {"type", "object"},
      {"properties",
       {{"preset", spec["properties"]["preset"]},
        {"base", described(ref("Spec"), "spec fields every job of the sweep shares")},
        {force_field().name, param_schema(force_field())},
        {warm_start_field().name,
         described(param_schema(warm_start_field()),
                   "every job warm-starts (see Job.warm_start), and the points are queued as a "
                   "nearest-neighbour chain so that each can branch from one before it")},
        {label_field().name,
         described(param_schema(label_field()), "given to every job of the sweep")},
        {"grid", grid},
        {"points", points},
        {"design", one_of_strings(service::design_kinds(), "a design drawn over `box`")},
        {sweep_n_field().name, param_schema(sweep_n_field())},
        {sweep_seed_field().name, param_schema(sweep_seed_field())},
        {"box", described(fields_schema(box), "the sampled ranges (each _lo at most its _hi)")}}},
      {"additionalProperties", false},
      // The preset, at the top or in base: a sweep, like a job, never silently gets one.
      {"anyOf",
       {{{"required", {"preset"}}},
        {{"required", {"base"}},
         {"properties", {{"base", {{"type", "object"}, {"required", {"preset"}}}}}}}}},
      {"oneOf",
       {{{"required", {"grid"}},
         {"properties",
          {{"points", false}, {"design", false}, {"n", false}, {"seed", false}, {"box", false}}}},
        {{"required", {"points"}},
         {"properties",
          {{"grid", false}, {"design", false}, {"n", false}, {"seed", false}, {"box", false}}}},
        {{"required", {"design"}},
         {"properties", {{"grid", false}, {"points", false}}},
         {"allOf", {by_design}}}}}};
}

}  // namespace repose::api
