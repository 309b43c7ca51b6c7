#include "api/spec_schema.hpp"

#include <cmath>
#include <sstream>

#include "api/presets.hpp"
#include "engine/drum/spec.hpp"
#include "spec/spec_json.hpp"

namespace repose::api {
namespace {

// The spec's fields, their kinds and ranges: the engine's table (engine::spec_fields()).
using Field = engine::SpecField;
using Kind = engine::SpecField::Kind;
using engine::DrumSpec;
using nlohmann::json;
using spec::auto_stopping_fields;
using spec::convention_names;
using spec::fixed_stopping_fields;
using spec::is_real;
using spec::mode_names;

// "a, b, c".
std::string joined(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

json bound(const Field& f, double v) {
  if (f.kind == Kind::kInteger) return static_cast<std::int64_t>(v);
  return v;
}

json number_schema(const Field& f) {
  json s = {{"type", f.kind == Kind::kInteger ? "integer" : "number"}};
  s[f.lo_open ? "exclusiveMinimum" : "minimum"] = bound(f, f.lo);
  s["maximum"] = bound(f, f.hi);
  return s;
}

// "paper 0.14, quick 0.14, tiny 0.08": what each preset sets a number field to.
std::string preset_values(const Field& f) {
  std::ostringstream o;
  for (const auto& name : engine::preset_names()) {
    DrumSpec spec;
    engine::preset_spec(name, &spec);
    const double v = f.get(spec);
    o << (o.tellp() > 0 ? ", " : "") << name << " ";
    if (std::isinf(v))
      o << "inf";
    else
      o << v;
  }
  return o.str();
}

json field_schema(const Field& f) {
  json s;
  switch (f.kind) {
    case Kind::kNumber:
    case Kind::kInteger:
      s = number_schema(f);
      break;
    case Kind::kFriction:
      s = {{"anyOf", json::array({number_schema(f), {{"const", "inf"}}})}};
      break;
    case Kind::kBool:
      s = {{"type", "boolean"}};
      break;
    case Kind::kAorMode:
      s = {{"type", "string"},
           {"enum", mode_names()},
           {"description",
            "fixed: statistics over [stats_from_s, duration_s]; auto: stop once "
            "steady, without drift, for steady_window_s and steady_window_turns with the "
            "mean's standard error within steady_sem_deg (or at max_duration_s), the window "
            "beginning no earlier than spin_up_s into a cold start"}};
      break;
    case Kind::kModulusConvention:
      s = {{"type", "string"}, {"enum", convention_names()}};
      break;
    case Kind::kPsd:
      s = {{"type", "array"},
           {"minItems", 2},
           {"maxItems", 100},
           {"description",
            "particle size distribution: cumulative volume fraction (0-1) at each diameter, "
            "both increasing"},
           {"items",
            {{"type", "object"},
             {"required", {"diameter_m", "cumulative_volume"}},
             {"additionalProperties", false},
             {"properties",
              {{"diameter_m", {{"type", "number"}}},
               {"cumulative_volume", {{"type", "number"}}}}}}}};
      break;
  }
  if (is_real(f)) {
    s["description"] =
        std::string(f.kind == Kind::kFriction ? "a number, or \"inf\" (no slip). " : "") +
        "Preset values: " + preset_values(f);
  }
  return s;
}

json contact_law_schema() {
  json props = json::object();
  for (const char* k : {"name", "version", "normal", "tangential", "rolling"})
    props[k] = {{"type", "string"}};
  return {{"type", "object"},
          {"properties", props},
          {"required", {"name", "version", "normal", "tangential", "rolling"}},
          {"additionalProperties", false}};
}

}  // namespace

json spec_json_schema() {
  json props = json::object();
  props["preset"] = {{"type", "string"},
                     {"enum", engine::preset_names()},
                     {"description",
                      "the fidelity whose values every field not given takes; required (no "
                      "default: a job names what it costs): " +
                          preset_costs_text()}};
  for (const Field& f : engine::spec_fields()) props[f.name] = field_schema(f);
  props["engine_version"] = {{"type", "string"},
                             {"description", "ignored (resolved specs carry it)"}};
  props["contact_law"] = {{"description", "ignored (resolved specs carry it)"}};
  return {{"type", "object"},
          {"description",
           "A preset plus overrides of its fields. Also checked: stats_from_s below duration_s "
           "(fixed mode), steady_window_s below max_duration_s and spin_up_s below max_duration_s "
           "minus the steady window (auto mode), and the fill needing "
           "at most max_particles (at most " +
               std::to_string(engine::kMaxParticlesLimit) + ") particles"},
          {"properties", props},
          {"additionalProperties", false}};
}

json resolved_spec_json_schema() {
  json props = json::object();
  json required = json::array();
  const std::set<std::string>& fixed_only = fixed_stopping_fields();
  const std::set<std::string>& auto_only = auto_stopping_fields();
  for (const Field& f : engine::spec_fields()) {
    props[f.name] = field_schema(f);
    if (!fixed_only.count(f.name) && !auto_only.count(f.name)) required.push_back(f.name);
  }
  json fixed_excludes = json::object(), auto_excludes = json::object();
  for (const std::string& k : auto_only) fixed_excludes[k] = false;
  for (const std::string& k : fixed_only) auto_excludes[k] = false;
  props["engine_version"] = {{"type", "string"}};
  props["contact_law"] = contact_law_schema();
  required.push_back("engine_version");
  required.push_back("contact_law");
  const json fixed = {{"properties", {{"mode", {{"const", mode_names()[0]}}}}}};
  return {{"type", "object"},
          {"description",
           "Every field of the spec that ran, including the contact law; only the stopping "
           "fields of its mode (fixed: " +
               joined(fixed_only) + "; auto: " + joined(auto_only) + ")"},
          {"properties", props},
          {"required", required},
          {"additionalProperties", false},
          {"if", fixed},
          {"then", {{"required", fixed_only}, {"properties", fixed_excludes}}},
          {"else", {{"required", auto_only}, {"properties", auto_excludes}}}};
}

}  // namespace repose::api
