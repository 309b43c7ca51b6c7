#include "engine/drum/fill_key.hpp"

#include <cstdio>
#include <initializer_list>
#include <utility>

#include "engine/drum/time_step.hpp"
#include "engine/fnv1a.hpp"

namespace repose::engine {
namespace {

// Appends "name=value;" for each pair, the value in %.17g (every bit of it).
void append(std::string& key, std::initializer_list<std::pair<const char*, double>> fields) {
  char buf[64];
  for (const auto& [name, v] : fields) {
    std::snprintf(buf, sizeof buf, "%s=%.17g;", name, v);
    key += buf;
  }
}

}  // namespace

std::string fill_key(const DrumSpec& s) {
  std::string key = "fill-v2;";
  // clang-format off
  append(key, {{"D", s.drum_diameter_m}, {"L", s.drum_length_m},
               {"periodic", s.periodic_axial ? 1 : 0}, {"fill", s.fill_fraction},
               {"bulk", s.bulk_density_kg_m3}, {"phi", s.packing_fraction}});
  for (const PsdPoint& q : s.psd_points())
    append(key, {{"psd_d", q.diameter_m}, {"psd_p", q.cumulative_volume}});
  append(key, {{"scale", s.psd_scale}, {"seed", static_cast<double>(s.seed)},
               {"E", s.youngs_modulus_pa}, {"G", s.shear_modulus_pa}, {"nu", s.poisson_ratio},
               {"conv", s.modulus_convention == ModulusConvention::kPhysical ? 1 : 0},
               {"e", s.restitution}, {"gt", s.tangential_damping}, {"er", s.rolling_damping_kg_s},
               {"cms", s.cylinder_mu_s}, {"cmr", s.cylinder_mu_r},
               {"ems", s.end_wall_mu_s}, {"emr", s.end_wall_mu_r},
               {"sms", s.settle_mu_s}, {"smr", s.settle_mu_r}, {"ser", s.settle_energy_ratio},
               {"smax", s.settle_max_s}, {"g", s.gravity_m_s2}, {"dt", run_time_step(s)}});
  // clang-format on
  return fnv1a_hex(key);
}

}  // namespace repose::engine
