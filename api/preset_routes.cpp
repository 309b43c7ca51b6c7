#include "api/preset_routes.hpp"

#include <optional>
#include <string>

#include "api/json_response.hpp"
#include "api/json_schema.hpp"
#include "api/openapi_schemas.hpp"
#include "engine/drum/fill.hpp"
#include "engine/drum/spec.hpp"
#include "engine/drum/time_step.hpp"
#include "service/results.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

// The volume-weighted median diameter [m] of the spec's size distribution (linear in d between
// the points of its completed volume CDF), or null when the PSD is invalid.
json d50_m(const engine::DrumSpec& spec) {
  const std::optional<engine::SizeDistribution> psd = engine::spec_psd(spec);
  if (!psd) return nullptr;
  const auto& d = psd->diameters();
  const auto& c = psd->cumulative();
  for (std::size_t i = 1; i < d.size(); ++i)
    if (c[i] >= 0.5) return d[i - 1] + (0.5 - c[i - 1]) / (c[i] - c[i - 1]) * (d[i] - d[i - 1]);
  return d.back();
}

json preset_json(service::App& app, const std::string& name, const json& defaults) {
  engine::DrumSpec spec;
  engine::preset_spec(name, &spec);
  const bool fixed = spec.mode == engine::AorMode::kFixed;
  json default_for = json::array();
  for (const json& d : defaults)
    if (d["preset"] == name)
      default_for.push_back(d["method"].get<std::string>() + " " + d["path"].get<std::string>());
  return {{"name", name},
          {"purpose", engine::preset_purpose(name)},
          {"drum_diameter_m", spec.drum_diameter_m},
          {"drum_length_m", spec.drum_length_m},
          {"periodic_axial", spec.periodic_axial},
          {"d50_m", d50_m(spec)},
          {"n_particles_estimate", engine::estimated_particles(spec)},
          {"mode", names::name_of(spec.mode)},
          {"max_rotation_s", fixed ? spec.duration_s : spec.max_duration_s},
          {"max_particle_steps", engine::max_particle_steps(spec)},
          {"n_results", service::count_results(app, name)},
          {"default_for", default_for}};
}

Response get_presets(service::App& app, const Router& router) {
  const json defaults = preset_route_defaults(router);
  json presets = json::array();
  for (const std::string& name : engine::preset_names())
    presets.push_back(preset_json(app, name, defaults));
  return json_response(200, {{"presets", presets}, {"route_defaults", defaults}});
}

}  // namespace

json preset_route_defaults(const Router& router) {
  json out = json::array();
  for (const Route& route : router.routes()) {
    auto add = [&](const char* where, const json& preset) {
      out.push_back(
          {{"method", route.method}, {"path", route.pattern}, {"in", where}, {"preset", preset}});
    };
    for (const ParamDoc& p : route.doc.query)
      if (p.name == "preset" && p.fallback.is_string()) add("query", p.fallback);
    for (const Content& c : route.doc.body) {
      if (c.media_type != "application/json") continue;
      const json* preset = &c.schema;
      for (const char* key : {"properties", "preset", "default"}) {
        preset = preset->is_object() && preset->contains(key) ? &(*preset)[key] : nullptr;
        if (!preset) break;
      }
      if (preset && preset->is_string()) add("body", *preset);
    }
  }
  return out;
}

json preset_schemas() {
  using namespace schema;
  const Json preset =
      object({{"name", one_of_strings(engine::preset_names())},
              {"purpose", string("what the preset is for, in words")},
              {"drum_diameter_m", number()},
              {"drum_length_m", number("the drum's depth, or the slice's thickness when periodic")},
              {"periodic_axial", boolean("a periodic slice of the drum, without end walls")},
              {"d50_m", nullable(number("volume-weighted median particle diameter, m"))},
              {"n_particles_estimate", integer("particles its fill asks for (solid volume / mean "
                                               "particle volume)")},
              {"mode", one_of_strings(names::all_names<engine::AorMode>(),
                                      "fixed: a set duration; auto: until the AoR is steady")},
              {"max_rotation_s", number("the longest rotation a run takes (duration_s, or "
                                        "max_duration_s in auto mode), s")},
              {"max_particle_steps", number("upper bound on a run's cost in particle-steps (about "
                                            "1e-7 s of one core each)")},
              {"n_results", integer("results of this preset stored here")},
              {"default_for", array(string(),
                                    "the routes (METHOD /path) that take this preset when "
                                    "a request names none")}});
  const Json route_default = object({{"method", string()},
                                     {"path", string("the route's path pattern")},
                                     {"in", one_of_strings({"query", "body"})},
                                     {"preset", one_of_strings(engine::preset_names())}});
  return {
      {"PresetList", object({{"presets", array(preset, "every preset the engine knows")},
                             {"route_defaults",
                              array(route_default,
                                    "every route with a preset parameter or body field that has a "
                                    "default: the preset a request without one gets")}})}};
}

void add_preset_routes(Router& router, service::App& app) {
  service::App* c = &app;
  const Router* table = &router;
  router.add({"GET",
              "/v1/presets",
              [c, table](const Request&) { return get_presets(*c, *table); },
              {"Every preset (fidelity) the engine knows: its purpose, drum, particles, run "
               "length and stored results, and the routes that default to it",
               {},
               "Read-only. route_defaults is read from the routes' own parameter and body "
               "documentation, so it is what a request without a preset gets.",
               {200},
               {json_content(schema::ref("PresetList"))}}});
}

}  // namespace repose::api
