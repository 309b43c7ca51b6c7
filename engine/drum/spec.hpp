// DrumSpec: every input of one rotating-drum DEM run, in SI units (angles in rad, speeds in
// rad/s except `rpm`, which is kept because it is the user's own quantity), with the table of its
// fields and their allowed values, and validate(), which owns the spec's invariants. A plain
// value type: copy it freely; it is not shared between threads by the engine.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/psd.hpp"
#include "names/enum_names.hpp"

namespace repose::engine {

// How the AoR statistics window is chosen.
enum class AorMode {
  kFixed,  // run duration_s, statistics over [stats_from_s, duration_s] (the paper: 30 s, 15-30 s)
  kAuto,   // stop once steady for steady_window_s and steady_window_turns, without drift (or at
           // max_duration_s), statistics over that window
};

// Effective-modulus convention: the paper does not say which one MercuryDPM was fed.
enum class ModulusConvention {
  kLiteral,   // E* = E_reduced, G* = G_reduced for every pair (docs/contact-model.md §10 default)
  kPhysical,  // E* = E/(2(1-nu^2)), G* = G/(2(2-nu)) for pairs; rigid-wall values for walls
};

// The names a spec document writes the two enums' values as.
inline constexpr names::EnumName<AorMode> kAorModeNames[] = {{AorMode::kFixed, "fixed"},
                                                             {AorMode::kAuto, "auto"}};
static_assert(names::is_dense(kAorModeNames));
constexpr std::span<const names::EnumName<AorMode>> enum_names(AorMode) {
  return kAorModeNames;
}
inline constexpr names::EnumName<ModulusConvention> kModulusConventionNames[] = {
    {ModulusConvention::kLiteral, "literal"}, {ModulusConvention::kPhysical, "physical"}};
static_assert(names::is_dense(kModulusConventionNames));
constexpr std::span<const names::EnumName<ModulusConvention>> enum_names(ModulusConvention) {
  return kModulusConventionNames;
}

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Hard limits no spec may exceed, whatever its own max_particles says.
inline constexpr std::int64_t kMaxParticlesLimit = 300000;
inline constexpr double kMaxSimulatedSeconds = 600;  // any one duration field [s]

// A spec that breaks an invariant: which field, what it may be, and a sentence saying both.
struct DrumSpecError {
  std::string field;    // the DrumSpec member at fault (also its JSON key)
  std::string allowed;  // its allowed values, e.g. "[0.1, 200]" or "below duration_s (30)"
  std::string message;  // for people: names the field, its value and what is allowed
};

struct DrumSpec {
  // Geometry: drum axis along y through the origin, gravity along -z.
  double drum_diameter_m = 0.14;
  double drum_length_m = 0.18;  // full depth, or the slice thickness when periodic_axial
  bool periodic_axial = false;  // slice run: periodic in y, no end plates

  // Fill and particles.
  double fill_fraction = 0.40;          // bulk volume / drum volume
  double bulk_density_kg_m3 = 368.0;    // loose bulk density of the powder
  double packing_fraction = 0.58;       // particle density = bulk density / packing fraction
  std::vector<PsdPoint> psd;            // empty: Table 1 of the paper
  double psd_scale = 5.0;               // diameters are multiplied by this
  std::uint64_t seed = 1;               // insertion and size sampling
  std::int64_t max_particles = 200000;  // refuse specs that would need more

  // Material (reduced moduli, see docs/contact-model.md §10).
  double youngs_modulus_pa = 1.325e6;  // E, already softened x1e-3
  double shear_modulus_pa = 4.0e5;     // G, already softened x1e-3
  double poisson_ratio = 0.4;
  ModulusConvention modulus_convention = ModulusConvention::kLiteral;
  double restitution = 0.5;
  double tangential_damping = 0.0;    // gamma_t, dimensionless
  double rolling_damping_kg_s = 0.0;  // eta_r, absolute

  // Friction per pair kind; kInfinity means no-slip.
  double mu_s = 0.8;
  double mu_r = 0.35;
  double cylinder_mu_s = kInfinity;
  double cylinder_mu_r = kInfinity;
  double end_wall_mu_s = 0.0;
  double end_wall_mu_r = 0.0;

  // Settling (drum at rest) before rotation starts; part of the fill inputs. While settling, the
  // tangential springs are damped like the normal ones (gamma_t = gamma_n) and rolling springs are
  // off by default, so elastic oscillations die out and the energy criterion can be met.
  double settle_mu_s = 0.5;
  double settle_mu_r = 0.0;
  double settle_energy_ratio = 1e-3;  // settled once E_kin / E_elastic falls below this
  double settle_max_s = 5.0;

  // Process.
  double rpm = 20.0;
  double gravity_m_s2 = 9.81;

  // Time stepping and AoR sampling.
  double dt_s = 0.0;  // 0: dt_rayleigh_fraction x Rayleigh time of R_min
  double dt_rayleigh_fraction = 0.2;
  AorMode mode = AorMode::kFixed;
  double duration_s = 30.0;       // fixed mode
  double stats_from_s = 15.0;     // fixed mode
  double steady_window_s = 10.0;  // auto mode
  double max_duration_s = 60.0;   // auto mode
  // Auto mode: keep rotating past steady_window_s until the steady mean's standard error (from
  // the series' autocorrelation) is at most this [deg]; 0: no target.
  double steady_sem_deg = 0.0;
  // Auto mode: the steady window also spans at least this many drum turns (60 / rpm s each), so
  // that a slow drum averages over its bed's slow recirculation; 0: no floor.
  double steady_window_turns = 0.0;
  // Auto mode, a cold start (from the bed at rest): the steady window begins no earlier than
  // this far into the rotation [s], so that the slow decay of the spin-up, which the drift test
  // cannot see inside a short window, is not averaged in; a warm start has no spin-up. 0: none.
  double spin_up_s = 0.0;
  double sample_interval_s = 0.1;

  // The PSD table the run uses: psd, or Table 1 when it is empty (unscaled).
  std::vector<PsdPoint> psd_points() const;

  // Auto mode: how long the steady window must be [s], steady_window_s or steady_window_turns
  // turns, whichever is longer.
  double steady_window_needed_s() const;
  // Auto mode: when the steady window may begin [s into the rotation]: spin_up_s for a cold
  // start, 0 for a warm one.
  double steady_window_earliest_s(bool warm_start) const { return warm_start ? 0.0 : spin_up_s; }

  // The first broken invariant, or nothing: every number in its range (spec_fields()), the
  // statistics window inside the run, a valid PSD, and a fill of at most max_particles.
  std::optional<DrumSpecError> validate() const;
};

// One field of DrumSpec as parsers and schemas see it (api/spec_json.cpp builds both from this
// table), with the allowed range validate() checks for the numeric ones.
struct SpecField {
  enum class Kind {
    kNumber,             // double in [lo, hi] (or (lo, hi] when lo_open)
    kInteger,            // seed, max_particles: an integer in [lo, hi]
    kFriction,           // double in [lo, hi], or +infinity (no slip)
    kBool,               // periodic_axial
    kAorMode,            // mode
    kModulusConvention,  // modulus_convention
    kPsd,                // psd: the table of PsdPoint
  };
  const char* name;  // the DrumSpec member, also its JSON key
  Kind kind;
  double lo = 0.0, hi = 0.0;
  bool lo_open = false;                        // lo itself is not allowed
  double (*get)(const DrumSpec&) = nullptr;    // numeric kinds: the value, as a double
  void (*set)(DrumSpec&, double v) = nullptr;  // numeric kinds: stores v (already in range)

  // False for NaN; a friction also takes +infinity.
  bool contains(double v) const;
  // "[lo, hi]" or "(lo, hi]", plus " or \"inf\"" for a friction.
  std::string range_text() const;
  // The error of value v, which contains() refuses.
  DrumSpecError out_of_range(double v) const;
};

// Every field, in a fixed order (validate() reports the first fault in it).
const std::vector<SpecField>& spec_fields();

// The named presets: "paper" (full-depth drum as in the study), "quick" (periodic slice of the
// same cross-section and particles, auto mode), "coarse" (the study preset: particles 8x, a
// thinner slice) and "tiny" (a few hundred particles, for tests).
// Returns false for an unknown name and leaves *out untouched.
bool preset_spec(std::string_view name, DrumSpec* out);

// The preset names, for messages and schemas.
std::vector<std::string> preset_names();

// What a preset is for, in a sentence or two (GET /v1/presets); "" for an unknown name.
std::string preset_purpose(std::string_view name);

// The paper's Table 1 (volume-cumulative, unscaled).
std::vector<PsdPoint> table1_psd();

}  // namespace repose::engine
