#include "api/spec_json.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>

#include "api/param_doc.hpp"
#include "api/presets.hpp"
#include "engine/contact/model.hpp"
#include "engine/drum/spec.hpp"
#include "engine/fnv1a.hpp"
#include "repose/version.hpp"

namespace repose::api {
namespace {

using engine::DrumSpec;
using nlohmann::json;
using Field = engine::SpecField;
using Kind = engine::SpecField::Kind;

// The spec's fields, their kinds and ranges: the engine's table (engine/drum/spec.hpp).
const std::vector<Field>& fields() {
  return engine::spec_fields();
}

// A real-valued field (a number or a friction), written and described as such.
bool is_real(const Field& f) {
  return f.kind == Kind::kNumber || f.kind == Kind::kFriction;
}

// The engine's account of a broken invariant, in the API's terms (a value outside its range).
SpecError spec_error_of(const engine::DrumSpecError& e) {
  return {e.field, e.message, true};
}

// The strings of the enum fields, in the order of their engine enums.
const std::vector<std::string>& mode_names() {
  static const std::vector<std::string> all = names::all_names<engine::AorMode>();
  return all;
}
const std::vector<std::string>& convention_names() {
  static const std::vector<std::string> all = names::all_names<engine::ModulusConvention>();
  return all;
}

// The stopping fields of each mode: a resolved spec carries only its own mode's.
const std::set<std::string>& fixed_stopping_fields() {
  static const std::set<std::string> names = {"duration_s", "stats_from_s"};
  return names;
}
const std::set<std::string>& auto_stopping_fields() {
  static const std::set<std::string> names = {"steady_window_s", "steady_window_turns",
                                              "max_duration_s", "steady_sem_deg", "spin_up_s"};
  return names;
}

// "a, b, c".
std::string joined(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// "\"a\" or \"b\"".
std::string quoted_pair(const std::vector<std::string>& names) {
  return "\"" + names[0] + "\" or \"" + names[1] + "\"";
}

SpecError type_error(const std::string& field, const std::string& what) {
  return {field, field + " must be " + what, false};
}

std::optional<SpecError> apply_field(const Field& f, const json& v, DrumSpec* s) {
  switch (f.kind) {
    case Kind::kNumber:
    case Kind::kFriction: {
      double x;
      if (v.is_number()) {
        x = v.get<double>();
      } else if (f.kind == Kind::kFriction && v.is_string() && v.get<std::string>() == "inf") {
        x = std::numeric_limits<double>::infinity();
      } else {
        return type_error(f.name, f.kind == Kind::kFriction ? "a number or \"inf\"" : "a number");
      }
      if (!f.contains(x)) return spec_error_of(f.out_of_range(x));
      f.set(*s, x);
      return std::nullopt;
    }
    case Kind::kInteger: {
      if (!v.is_number_integer() &&
          !(v.is_number() && std::floor(v.get<double>()) == v.get<double>()))
        return type_error(f.name, "an integer");
      const double x = v.get<double>();
      // A double rounds 2^53 + 1 to 2^53: integers that large are compared exactly.
      const bool above =
          v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(f.hi);
      if (above || !f.contains(x)) return spec_error_of(f.out_of_range(x));
      f.set(*s, x);
      return std::nullopt;
    }
    case Kind::kBool:
      if (!v.is_boolean()) return type_error(f.name, "true or false");
      s->periodic_axial = v.get<bool>();
      return std::nullopt;
    case Kind::kAorMode: {
      if (!v.is_string()) return type_error(f.name, quoted_pair(mode_names()));
      const std::string m = v.get<std::string>();
      const std::optional<engine::AorMode> mode = names::parse<engine::AorMode>(m);
      if (!mode)
        return SpecError{f.name,
                         "mode must be " + quoted_pair(mode_names()) + ", not \"" + m + "\"", true};
      s->mode = *mode;
      return std::nullopt;
    }
    case Kind::kModulusConvention: {
      if (!v.is_string()) return type_error(f.name, quoted_pair(convention_names()));
      const auto convention = names::parse<engine::ModulusConvention>(v.get<std::string>());
      if (!convention)
        return SpecError{f.name, "modulus_convention must be " + quoted_pair(convention_names()),
                         true};
      s->modulus_convention = *convention;
      return std::nullopt;
    }
    case Kind::kPsd: {
      if (!v.is_array() || v.size() < 2 || v.size() > 100)
        return type_error(f.name,
                          "an array of 2 to 100 {\"diameter_m\", \"cumulative_volume\"} points");
      std::vector<engine::PsdPoint> psd;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const json& q = v[i];
        const std::string where = "psd[" + std::to_string(i) + "]";
        if (!q.is_object() || !q.contains("diameter_m") || !q.contains("cumulative_volume") ||
            q.size() != 2 || !q["diameter_m"].is_number() || !q["cumulative_volume"].is_number())
          return type_error(where, "{\"diameter_m\": number, \"cumulative_volume\": number}");
        psd.push_back({q["diameter_m"].get<double>(), q["cumulative_volume"].get<double>()});
      }
      s->psd = psd;
      return std::nullopt;
    }
  }
  return std::nullopt;
}

// A resolved spec (what spec_to_json writes): every field set, so no preset's values are read.
bool is_resolved(const json& body) {
  if (!body.contains("engine_version") || !body.contains("mode")) return false;
  const bool fixed = body["mode"] == mode_names()[0];  // else auto (or refused later)
  const std::set<std::string>& unused = fixed ? auto_stopping_fields() : fixed_stopping_fields();
  for (const Field& f : fields())
    if (!unused.count(f.name) && !body.contains(f.name)) return false;
  return true;
}

}  // namespace

std::optional<SpecError> validate_spec(const DrumSpec& s) {
  if (const auto error = s.validate()) return spec_error_of(*error);
  return std::nullopt;
}

std::optional<SpecError> spec_from_json(const json& body, DrumSpec* out,
                                        std::initializer_list<const char*> ignored) {
  if (!body.is_object()) return SpecError{"", "the spec must be a JSON object", false};
  DrumSpec spec;
  const bool named = body.contains("preset");
  if (!named && !is_resolved(body))
    return SpecError{"preset", missing_preset("preset").message(), false, false, true};
  if (named && !body["preset"].is_string())
    return type_error("preset", "a string, " + one_of_text(engine::preset_names()));
  const std::string preset = named ? body["preset"].get<std::string>() : std::string();
  if (named && !engine::preset_spec(preset, &spec))
    return SpecError{
        "preset",
        "preset must be " + one_of_text(engine::preset_names()) + " (got \"" + preset + "\")",
        true};
  for (auto it = body.begin(); it != body.end(); ++it) {
    const std::string& key = it.key();
    if (key == "preset" || key == "engine_version" || key == "contact_law") continue;
    bool skip = false;
    for (const char* name : ignored) skip = skip || key == name;
    if (skip) continue;
    const Field* field = nullptr;
    for (const Field& f : fields())
      if (key == f.name) field = &f;
    if (field == nullptr) return SpecError{key, "unknown field \"" + key + "\"", false, true};
    if (auto err = apply_field(*field, it.value(), &spec)) return err;
  }
  if (auto err = validate_spec(spec)) return err;
  *out = spec;
  return std::nullopt;
}

json spec_to_json(const DrumSpec& s) {
  json j;
  // Each mode's own stopping fields only: an auto-mode run never reads duration_s/stats_from_s.
  const bool fixed = s.mode == engine::AorMode::kFixed;
  const std::set<std::string>& unused = fixed ? auto_stopping_fields() : fixed_stopping_fields();
  for (const Field& f : fields()) {
    if (is_real(f) && !unused.count(f.name)) {
      const double v = f.get(s);
      j[f.name] = std::isinf(v) ? json("inf") : json(v);
    }
  }
  j["periodic_axial"] = s.periodic_axial;
  j["seed"] = s.seed;
  j["max_particles"] = s.max_particles;
  j["mode"] = names::name_of(s.mode);
  j["modulus_convention"] = names::name_of(s.modulus_convention);
  json psd = json::array();
  for (const auto& q : s.psd_points())
    psd.push_back({{"diameter_m", q.diameter_m}, {"cumulative_volume", q.cumulative_volume}});
  j["psd"] = psd;
  j["engine_version"] = kVersion;
  const engine::ContactLawId& law = engine::kContactLaw;
  j["contact_law"] = {
      {"name", law.name},       {"version", law.version},
      {"normal", law.normal},   {"tangential", law.tangential},
      {"rolling", law.rolling},
  };
  return j;
}

namespace {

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
  for (const Field& f : fields()) props[f.name] = field_schema(f);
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
  for (const Field& f : fields()) {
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

std::string spec_hash(const DrumSpec& s) {
  return engine::fnv1a_hex(spec_to_json(s).dump());
}

std::string branch_key(const DrumSpec& s) {
  const DrumSpec d;
  DrumSpec b = s;
  b.mu_s = d.mu_s;
  b.mu_r = d.mu_r;
  b.rpm = d.rpm;
  b.mode = d.mode;
  b.duration_s = d.duration_s;
  b.stats_from_s = d.stats_from_s;
  b.steady_window_s = d.steady_window_s;
  b.max_duration_s = d.max_duration_s;
  b.steady_sem_deg = d.steady_sem_deg;
  b.steady_window_turns = d.steady_window_turns;
  b.spin_up_s = d.spin_up_s;
  b.sample_interval_s = d.sample_interval_s;
  return "branch-" + spec_hash(b);
}

}  // namespace repose::api
