#include "api/spec_json.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

#include "engine/contact/model.hpp"
#include "engine/drum/fill.hpp"
#include "engine/fnv1a.hpp"
#include "repose/version.hpp"

namespace repose::api {
namespace {

using engine::DrumSpec;
using nlohmann::json;

// Hard limits that no spec may exceed, whatever it sets max_particles to.
constexpr double kParticleLimit = 300000;
constexpr double kDurationLimit = 600;  // simulated seconds

enum class Kind { kNumber, kInteger, kFriction, kBool, kMode, kConvention, kPsd };

struct Field {
  const char* name;
  Kind kind;
  double lo, hi;                             // allowed closed range for numbers
  bool lo_open;                              // true: lo itself is not allowed
  std::function<double&(DrumSpec&)> number;  // for kNumber and kFriction
};

std::string range_text(const Field& f) {
  std::ostringstream o;
  o << (f.lo_open ? "(" : "[") << f.lo << ", " << f.hi << "]";
  if (f.kind == Kind::kFriction) o << " or \"inf\"";
  return o.str();
}

#define NUM(member, lo, hi)                                                                 \
  Field {                                                                                   \
#member, Kind::kNumber, lo, hi, false, [](DrumSpec & s) -> double& { return s.member; } \
  }
#define NUM_OPEN(member, lo, hi)                                                           \
  Field {                                                                                  \
#member, Kind::kNumber, lo, hi, true, [](DrumSpec & s) -> double& { return s.member; } \
  }
#define FRICTION(member, hi)                                                                   \
  Field {                                                                                      \
#member, Kind::kFriction, 0.0, hi, false, [](DrumSpec & s) -> double& { return s.member; } \
  }

const std::vector<Field>& fields() {
  static const std::vector<Field> table = {
      NUM_OPEN(drum_diameter_m, 0.01, 2.0),
      NUM_OPEN(drum_length_m, 0.002, 2.0),
      Field{"periodic_axial", Kind::kBool, 0, 1, false, nullptr},
      NUM_OPEN(fill_fraction, 0.02, 0.85),
      NUM(bulk_density_kg_m3, 10.0, 20000.0),
      NUM(packing_fraction, 0.3, 0.74),
      Field{"psd", Kind::kPsd, 0, 0, false, nullptr},
      NUM_OPEN(psd_scale, 0.0, 100.0),
      Field{"seed", Kind::kInteger, 0, 9007199254740992.0, false, nullptr},
      Field{"max_particles", Kind::kInteger, 1, kParticleLimit, false, nullptr},
      NUM(youngs_modulus_pa, 1e3, 1e12),
      NUM(shear_modulus_pa, 1e3, 1e12),
      NUM(poisson_ratio, 0.0, 0.499),
      Field{"modulus_convention", Kind::kConvention, 0, 0, false, nullptr},
      NUM_OPEN(restitution, 0.0, 1.0),
      NUM(tangential_damping, 0.0, 10.0),
      NUM(rolling_damping_kg_s, 0.0, 1e3),
      NUM(mu_s, 0.0, 10.0),
      NUM(mu_r, 0.0, 10.0),
      FRICTION(cylinder_mu_s, 10.0),
      FRICTION(cylinder_mu_r, 10.0),
      FRICTION(end_wall_mu_s, 10.0),
      FRICTION(end_wall_mu_r, 10.0),
      NUM(settle_mu_s, 0.0, 10.0),
      NUM(settle_mu_r, 0.0, 10.0),
      NUM_OPEN(settle_energy_ratio, 0.0, 1.0),
      NUM(settle_max_s, 0.05, 60.0),
      NUM(rpm, 0.1, 200.0),
      NUM(gravity_m_s2, 0.1, 100.0),
      NUM(dt_s, 0.0, 1e-3),
      NUM_OPEN(dt_rayleigh_fraction, 0.0, 0.5),
      Field{"mode", Kind::kMode, 0, 0, false, nullptr},
      NUM(duration_s, 0.2, kDurationLimit),
      NUM(stats_from_s, 0.0, kDurationLimit),
      NUM(steady_window_s, 0.2, kDurationLimit),
      NUM(max_duration_s, 0.2, kDurationLimit),
      NUM(sample_interval_s, 0.01, 1.0),
  };
  return table;
}

#undef NUM
#undef NUM_OPEN
#undef FRICTION

// The strings of the enum fields, in the order of their engine enums.
const std::vector<std::string>& mode_names() {
  static const std::vector<std::string> names = {"fixed", "auto"};  // AorMode
  return names;
}
const std::vector<std::string>& convention_names() {
  static const std::vector<std::string> names = {"literal", "physical"};  // ModulusConvention
  return names;
}

// Index of `value` in `names`, or -1.
int index_of(const std::vector<std::string>& names, const std::string& value) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == value) return static_cast<int>(i);
  return -1;
}

// "\"a\" or \"b\"".
std::string quoted_pair(const std::vector<std::string>& names) {
  return "\"" + names[0] + "\" or \"" + names[1] + "\"";
}

SpecError type_error(const std::string& field, const std::string& what) {
  return {field, field + " must be " + what, false};
}

SpecError range_error(const Field& f, double v) {
  std::ostringstream o;
  o << f.name << " = " << v << " is outside the allowed range " << range_text(f);
  return {f.name, o.str(), true};
}

bool in_range(const Field& f, double v) {
  if (std::isnan(v)) return false;
  if (f.kind == Kind::kFriction && std::isinf(v) && v > 0) return true;
  return (f.lo_open ? v > f.lo : v >= f.lo) && v <= f.hi;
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
      if (!in_range(f, x)) return range_error(f, x);
      f.number(*s) = x;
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
      if (above || !in_range(f, x)) return range_error(f, x);
      if (std::string(f.name) == "seed")
        s->seed = static_cast<std::uint64_t>(x);
      else
        s->max_particles = static_cast<std::int64_t>(x);
      return std::nullopt;
    }
    case Kind::kBool:
      if (!v.is_boolean()) return type_error(f.name, "true or false");
      s->periodic_axial = v.get<bool>();
      return std::nullopt;
    case Kind::kMode: {
      if (!v.is_string()) return type_error(f.name, quoted_pair(mode_names()));
      const std::string m = v.get<std::string>();
      const int i = index_of(mode_names(), m);
      if (i < 0)
        return SpecError{f.name,
                         "mode must be " + quoted_pair(mode_names()) + ", not \"" + m + "\"", true};
      s->mode = static_cast<engine::AorMode>(i);
      return std::nullopt;
    }
    case Kind::kConvention: {
      if (!v.is_string()) return type_error(f.name, quoted_pair(convention_names()));
      const int i = index_of(convention_names(), v.get<std::string>());
      if (i < 0)
        return SpecError{f.name, "modulus_convention must be " + quoted_pair(convention_names()),
                         true};
      s->modulus_convention = static_cast<engine::ModulusConvention>(i);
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

std::string json_number_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::optional<SpecError> validate_spec(const DrumSpec& s) {
  DrumSpec copy = s;
  for (const Field& f : fields()) {
    if (f.number && !in_range(f, f.number(copy))) return range_error(f, f.number(copy));
  }
  if (s.mode == engine::AorMode::kFixed && s.stats_from_s >= s.duration_s)
    return SpecError{
        "stats_from_s",
        "stats_from_s must be below duration_s (" + json_number_text(s.duration_s) + ")", true};
  if (s.mode == engine::AorMode::kAuto && s.steady_window_s >= s.max_duration_s)
    return SpecError{
        "steady_window_s",
        "steady_window_s must be below max_duration_s (" + json_number_text(s.max_duration_s) + ")",
        true};
  if (s.max_particles > kParticleLimit)
    return SpecError{"max_particles", "max_particles must be at most 300000", true};
  const std::int64_t n = engine::estimated_particles(s);
  if (n <= 0)
    return SpecError{
        "psd", "psd must be increasing in diameter and cumulative volume, within [0, 1]", true};
  if (n > s.max_particles)
    return SpecError{"fill_fraction",
                     "this fill needs about " + std::to_string(n) +
                         " particles, more than max_particles = " + std::to_string(s.max_particles),
                     true};
  return std::nullopt;
}

std::optional<SpecError> spec_from_json(const json& body, DrumSpec* out,
                                        std::initializer_list<const char*> ignored) {
  if (!body.is_object()) return SpecError{"", "the spec must be a JSON object", false};
  std::string preset = "quick";
  if (body.contains("preset")) {
    if (!body["preset"].is_string()) return type_error("preset", "a string: paper, quick or tiny");
    preset = body["preset"].get<std::string>();
  }
  DrumSpec spec;
  if (!engine::preset_spec(preset, &spec))
    return SpecError{"preset", "preset must be one of paper, quick, tiny (got \"" + preset + "\")",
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
  DrumSpec copy = s;
  json j;
  // Each mode's own stopping fields only: an auto-mode run never reads duration_s/stats_from_s.
  const bool fixed = s.mode == engine::AorMode::kFixed;
  const std::set<std::string> unused =
      fixed ? std::set<std::string>{"steady_window_s", "max_duration_s"}
            : std::set<std::string>{"duration_s", "stats_from_s"};
  for (const Field& f : fields()) {
    if (f.number && !unused.count(f.name)) {
      const double v = f.number(copy);
      j[f.name] = std::isinf(v) ? json("inf") : json(v);
    }
  }
  j["periodic_axial"] = s.periodic_axial;
  j["seed"] = s.seed;
  j["max_particles"] = s.max_particles;
  j["mode"] = mode_names().at(static_cast<std::size_t>(s.mode));
  j["modulus_convention"] = convention_names().at(static_cast<std::size_t>(s.modulus_convention));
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
    const double v = f.number(spec);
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
    case Kind::kMode:
      s = {{"type", "string"},
           {"enum", mode_names()},
           {"description",
            "fixed: statistics over [stats_from_s, duration_s]; auto: stop once "
            "steady for steady_window_s (or at max_duration_s)"}};
      break;
    case Kind::kConvention:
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
  if (f.number) {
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
                     {"default", "quick"},
                     {"description", "the fidelity whose values every field not given takes"}};
  for (const Field& f : fields()) props[f.name] = field_schema(f);
  props["engine_version"] = {{"type", "string"},
                             {"description", "ignored (resolved specs carry it)"}};
  props["contact_law"] = {{"description", "ignored (resolved specs carry it)"}};
  return {{"type", "object"},
          {"description",
           "A preset plus overrides of its fields. Also checked: stats_from_s below duration_s "
           "(fixed mode), steady_window_s below max_duration_s (auto mode), and the fill needing "
           "at most max_particles (at most " +
               std::to_string(static_cast<long>(kParticleLimit)) + ") particles"},
          {"properties", props},
          {"additionalProperties", false}};
}

json resolved_spec_json_schema() {
  json props = json::object();
  json required = json::array();
  const std::set<std::string> stopping = {"duration_s", "stats_from_s", "steady_window_s",
                                          "max_duration_s"};
  for (const Field& f : fields()) {
    props[f.name] = field_schema(f);
    if (!stopping.count(f.name)) required.push_back(f.name);
  }
  props["engine_version"] = {{"type", "string"}};
  props["contact_law"] = contact_law_schema();
  required.push_back("engine_version");
  required.push_back("contact_law");
  const json fixed = {{"properties", {{"mode", {{"const", mode_names()[0]}}}}}};
  return {{"type", "object"},
          {"description",
           "Every field of the spec that ran, including the contact law; only the stopping "
           "fields of its mode (fixed: duration_s, stats_from_s; auto: steady_window_s, "
           "max_duration_s)"},
          {"properties", props},
          {"required", required},
          {"additionalProperties", false},
          {"if", fixed},
          {"then",
           {{"required", {"duration_s", "stats_from_s"}},
            {"properties", {{"steady_window_s", false}, {"max_duration_s", false}}}}},
          {"else",
           {{"required", {"steady_window_s", "max_duration_s"}},
            {"properties", {{"duration_s", false}, {"stats_from_s", false}}}}}};
}

std::string spec_hash(const DrumSpec& s) {
  return engine::fnv1a_hex(spec_to_json(s).dump());
}

}  // namespace repose::api
