// DrumSpec's field table and validate(): the one place the spec's invariants and its fields'
// roles (what the fill, the branch and the run are) are written.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/drum/fill.hpp"
#include "engine/drum/spec.hpp"
#include "quantities/input_ranges.hpp"

namespace repose::engine {
namespace {

using Kind = SpecField::Kind;

// A field's role and its name in the fill key (SpecField::role, fill_name).
struct Role {
  SpecRole role;
  const char* fill_name;
};
constexpr Role role_fill(const char* key) {
  return {SpecRole::kFill, key};
}
constexpr Role role_fill_step() {
  return {SpecRole::kFillStep, nullptr};
}
constexpr Role role_branch() {
  return {SpecRole::kBranch, nullptr};
}
constexpr Role role_run() {
  return {SpecRole::kRun, nullptr};
}

// clang-format off
#define REPOSE_COPY(member) [](const DrumSpec& from, DrumSpec& to) { to.member = from.member; }
// A double member: its name, kind, role (a Role), range and accessors.
#define REPOSE_REAL(member, kind, r, lo, hi, lo_open)                         \
  SpecField{#member, kind, (r).role, (r).fill_name, lo, hi, lo_open,          \
            [](const DrumSpec& s) { return s.member; },                       \
            [](DrumSpec& s, double v) { s.member = v; }, REPOSE_COPY(member)}
#define NUM(member, r, lo, hi) REPOSE_REAL(member, Kind::kNumber, r, lo, hi, false)
#define NUM_OPEN(member, r, lo, hi) REPOSE_REAL(member, Kind::kNumber, r, lo, hi, true)
#define FRICTION(member, r, hi) REPOSE_REAL(member, Kind::kFriction, r, 0.0, hi, false)
// A member carrying a quantity of quantities/input_ranges.hpp, with that quantity's range.
#define QUANTITY(member, r, q) REPOSE_REAL(member, Kind::kNumber, r, q.lo, q.hi, q.lo_open)
// An integer member, stored from a double already known to be integral and in range.
#define INTEGER(member, type, r, lo, hi)                                      \
  SpecField{#member, Kind::kInteger, (r).role, (r).fill_name, lo, hi, false,  \
            [](const DrumSpec& s) { return static_cast<double>(s.member); },  \
            [](DrumSpec& s, double v) { s.member = static_cast<type>(v); },   \
            REPOSE_COPY(member)}
#define OTHER(member, kind, r)                                                \
  SpecField{#member, kind, (r).role, (r).fill_name, 0.0, 0.0, false,          \
            nullptr, nullptr, REPOSE_COPY(member)}
// clang-format on

const double kMaxParticles = static_cast<double>(kMaxParticlesLimit);

std::string number_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

const std::vector<SpecField>& spec_fields() {
  static const std::vector<SpecField> table = {
      // Geometry.
      QUANTITY(drum_diameter_m, role_fill("D"), quantities::kDrumDiameterM),
      NUM_OPEN(drum_length_m, role_fill("L"), 0.002, 2.0),
      OTHER(periodic_axial, Kind::kBool, role_fill("periodic")),
      // Fill and particles.
      NUM_OPEN(fill_fraction, role_fill("fill"), 0.02, 0.85),
      NUM(bulk_density_kg_m3, role_fill("bulk"), 10.0, 20000.0),
      NUM(packing_fraction, role_fill("phi"), 0.3, 0.74),
      OTHER(psd, Kind::kPsd, role_fill("psd")),
      NUM_OPEN(psd_scale, role_fill("scale"), 0.0, 100.0),
      INTEGER(seed, std::uint64_t, role_fill("seed"), 0, 9007199254740992.0),
      INTEGER(max_particles, std::int64_t, role_branch(), 1, kMaxParticles),
      // Material.
      NUM(youngs_modulus_pa, role_fill("E"), 1e3, 1e12),
      NUM(shear_modulus_pa, role_fill("G"), 1e3, 1e12),
      NUM(poisson_ratio, role_fill("nu"), 0.0, 0.499),
      OTHER(modulus_convention, Kind::kModulusConvention, role_fill("conv")),
      NUM_OPEN(restitution, role_fill("e"), 0.0, 1.0),
      NUM(tangential_damping, role_fill("gt"), 0.0, 10.0),
      NUM(rolling_damping_kg_s, role_fill("er"), 0.0, 1e3),
      // Friction per kind of contact.
      QUANTITY(mu_s, role_run(), quantities::kMuS),
      QUANTITY(mu_r, role_run(), quantities::kMuR),
      FRICTION(cylinder_mu_s, role_fill("cms"), quantities::kFriction.hi),
      FRICTION(cylinder_mu_r, role_fill("cmr"), quantities::kFriction.hi),
      FRICTION(end_wall_mu_s, role_fill("ems"), quantities::kFriction.hi),
      FRICTION(end_wall_mu_r, role_fill("emr"), quantities::kFriction.hi),
      // Settling.
      QUANTITY(settle_mu_s, role_fill("sms"), quantities::kFriction),
      QUANTITY(settle_mu_r, role_fill("smr"), quantities::kFriction),
      NUM_OPEN(settle_energy_ratio, role_fill("ser"), 0.0, 1.0),
      NUM(settle_max_s, role_fill("smax"), 0.05, 60.0),
      // Process.
      QUANTITY(rpm, role_run(), quantities::kRpm),
      NUM(gravity_m_s2, role_fill("g"), 0.1, 100.0),
      // Time stepping and AoR sampling.
      NUM(dt_s, role_fill_step(), 0.0, 1e-3),
      NUM_OPEN(dt_rayleigh_fraction, role_fill_step(), 0.0, 0.5),
      OTHER(mode, Kind::kAorMode, role_run()),
      NUM(duration_s, role_run(), 0.2, kMaxSimulatedSeconds),
      NUM(stats_from_s, role_run(), 0.0, kMaxSimulatedSeconds),
      NUM(steady_window_s, role_run(), 0.2, kMaxSimulatedSeconds),
      NUM(max_duration_s, role_run(), 0.2, kMaxSimulatedSeconds),
      NUM(steady_sem_deg, role_run(), 0.0, 10.0),
      NUM(steady_window_turns, role_run(), 0.0, 100.0),
      NUM(spin_up_s, role_run(), 0.0, kMaxSimulatedSeconds),
      NUM(sample_interval_s, role_fill_step(), 0.01, 1.0),
  };
  return table;
}

#undef REPOSE_COPY
#undef REPOSE_REAL
#undef NUM
#undef NUM_OPEN
#undef FRICTION
#undef QUANTITY
#undef INTEGER
#undef OTHER

bool SpecField::contains(double v) const {
  if (std::isnan(v)) return false;
  if (kind == Kind::kFriction && std::isinf(v) && v > 0) return true;
  return (lo_open ? v > lo : v >= lo) && v <= hi;
}

std::string SpecField::range_text() const {
  return quantities::range_text(lo, hi, lo_open) + (kind == Kind::kFriction ? " or \"inf\"" : "");
}

DrumSpecError SpecField::out_of_range(double v) const {
  return {name, range_text(),
          quantities::out_of_range_message(name, quantities::number_text(v), range_text())};
}

double DrumSpec::steady_window_needed_s() const {
  return std::max(steady_window_s, steady_window_turns * 60.0 / rpm);
}

std::optional<DrumSpecError> DrumSpec::validate() const {
  for (const SpecField& f : spec_fields()) {
    if (f.get && !f.contains(f.get(*this))) return f.out_of_range(f.get(*this));
  }
  if (mode == AorMode::kFixed && stats_from_s >= duration_s) {
    const std::string allowed = "below duration_s (" + number_text(duration_s) + ")";
    return DrumSpecError{"stats_from_s", allowed, "stats_from_s must be " + allowed};
  }
  if (mode == AorMode::kAuto && steady_window_s >= max_duration_s) {
    const std::string allowed = "below max_duration_s (" + number_text(max_duration_s) + ")";
    return DrumSpecError{"steady_window_s", allowed, "steady_window_s must be " + allowed};
  }
  if (mode == AorMode::kAuto && steady_window_turns * 60.0 / rpm >= max_duration_s) {
    const std::string allowed =
        "below max_duration_s x rpm / 60 (" + number_text(max_duration_s * rpm / 60.0) + ")";
    return DrumSpecError{
        "steady_window_turns", allowed,
        "steady_window_turns = " + number_text(steady_window_turns) + " must be " + allowed};
  }
  if (mode == AorMode::kAuto && spin_up_s + steady_window_needed_s() >= max_duration_s) {
    const std::string allowed = "below max_duration_s minus the steady window (" +
                                number_text(max_duration_s - steady_window_needed_s()) + ")";
    return DrumSpecError{"spin_up_s", allowed,
                         "spin_up_s = " + number_text(spin_up_s) + " must be " + allowed};
  }
  const std::int64_t n = estimated_particles(*this);
  if (n <= 0) {
    const std::string allowed = "increasing in diameter and cumulative volume, within [0, 1]";
    return DrumSpecError{"psd", allowed, "psd must be " + allowed};
  }
  if (n > max_particles) {
    return DrumSpecError{
        "fill_fraction",
        "a fill of at most max_particles = " + std::to_string(max_particles) + " particles",
        "this fill needs about " + std::to_string(n) +
            " particles, more than max_particles = " + std::to_string(max_particles)};
  }
  return std::nullopt;
}

}  // namespace repose::engine
