#include "spec/spec_json.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/contact/model.hpp"
#include "engine/drum/spec.hpp"
#include "repose/version.hpp"
#include "spec/presets.hpp"

namespace repose::spec {
namespace {

using engine::DrumSpec;
using nlohmann::json;
using Field = engine::SpecField;
using Kind = engine::SpecField::Kind;

// The spec's fields, their kinds and ranges: the engine's table (engine/drum/spec.hpp).
const std::vector<Field>& fields() {
  return engine::spec_fields();
}

// The engine's account of a broken invariant, in the spec module's terms (a value outside its
// range).
SpecError spec_error_of(const engine::DrumSpecError& e) {
  return {e.field, e.message, true};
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

const std::vector<std::string>& mode_names() {
  static const std::vector<std::string> all = names::all_names<engine::AorMode>();
  return all;
}

const std::vector<std::string>& convention_names() {
  static const std::vector<std::string> all = names::all_names<engine::ModulusConvention>();
  return all;
}

const std::set<std::string>& fixed_stopping_fields() {
  static const std::set<std::string> names = {"duration_s", "stats_from_s"};
  return names;
}

const std::set<std::string>& auto_stopping_fields() {
  static const std::set<std::string> names = {"steady_window_s", "steady_window_turns",
                                              "max_duration_s", "steady_sem_deg", "spin_up_s"};
  return names;
}

bool is_real(const Field& f) {
  return f.kind == Kind::kNumber || f.kind == Kind::kFriction;
}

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
    return SpecError{"preset", missing_preset_message("preset"), false, false, true};
  if (named && !body["preset"].is_string())
    return type_error("preset", "a string, " + preset_choice_text());
  const std::string preset = named ? body["preset"].get<std::string>() : std::string();
  if (named && !engine::preset_spec(preset, &spec))
    return SpecError{"preset",
                     "preset must be " + preset_choice_text() + " (got \"" + preset + "\")", true};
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

}  // namespace repose::spec
