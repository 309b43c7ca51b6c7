// The allowed range of every physical quantity a caller may give Repose: one entry per quantity,
// read by the job spec's field table (engine/drum/spec_fields.cpp), the prediction, calibration,
// sweep and diagnosis routes (api/), the results import and measured datasets, the command line
// (server/cli/: predict, calibrate, design, diagnose) and, through those, the OpenAPI document,
// so each quantity has one range everywhere. Also the one wording of a range error. Units are in the names: SI inside, with rpm
// and degrees as the units people give (the API edge's). Plain constexpr data and pure functions;
// thread-safe. No HTTP or engine code, so anything may include it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace repose::quantities {

// An interval of allowed values: [lo, hi], with either end open when marked so.
struct InputRange {
  std::string_view name;  // the field that carries the quantity (its unit in the name)
  double lo = 0.0, hi = 0.0;
  bool lo_open = false, hi_open = false;
  std::string_view what;  // the quantity in words, for help texts and documents

  // False for NaN and for values outside the interval.
  constexpr bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  // "[0, 10]", "(0, 90)": the interval as every message and help text writes it.
  std::string text() const;
};

// A particle's (and a wall's) sliding or rolling friction coefficient, dimensionless. A wall's
// may also be infinite (no slip; engine/drum/spec.hpp).
inline constexpr InputRange kMuS{"mu_s", 0.0, 10.0, false, false, "sliding friction coefficient"};
inline constexpr InputRange kMuR{"mu_r", 0.0, 10.0, false, false, "rolling friction coefficient"};
inline constexpr InputRange kFriction{"friction", 0.0, 10.0, false, false, "friction coefficient"};
// Drum speed, rpm (from 0.1: a drum at rest has no dynamic angle).
inline constexpr InputRange kRpm{"rpm", 0.1, 200.0, false, false, "drum speed, rpm"};
// Froude number sqrt(w^2 D / 2 g) of a stated speed; at 1 the bed centrifuges.
inline constexpr InputRange kFroude{"froude", 1e-4, 1.0, false, true, "Froude number"};
// Inner drum diameter, m: a 1 cm laboratory drum up to a 10 m plant drum.
inline constexpr InputRange kDrumDiameterM{"drum_diameter_m", 0.01, 10.0, false, false,
                                           "drum diameter, m"};
// A powder's volume median particle diameter d50, m (1 um to 10 cm): with a drum diameter, the
// drum-to-particle ratio D/d50 a scale-up prediction compares with the model's runs.
inline constexpr InputRange kParticleD50M{"particle_d50_m", 1e-6, 0.1, false, false,
                                          "volume median particle diameter d50, m"};
// A dynamic angle of repose, measured or targeted, deg.
inline constexpr InputRange kAorDeg{"aor_deg", 0.0,  90.0,
                                    true,      true, "dynamic angle of repose, deg"};
// The standard deviation stated for a measured or simulated AoR, deg. Below 0.01 deg one row
// would weigh 1e4 times one known to 1 deg and swamp a fit.
inline constexpr InputRange kAorSdDeg{"aor_sd_deg", 0.01,  45.0,
                                      false,        false, "standard deviation of an AoR, deg"};

// The sliding friction a calibration reads mu_r at on its locus (prior_mu_s, --prior-mu-s):
// inside the mu_s range the calibration searches (model::CalibrateOptions, the paper's range).
inline constexpr InputRange kPriorMuS{"prior_mu_s", 0.05, 1.0, false, false,
                                      "sliding friction chosen on the calibration locus"};
// A diagnosis's family-wise false-discovery probability (alpha, --alpha), Bonferroni over every
// test of every step.
inline constexpr InputRange kAlpha{"alpha", 1e-9, 0.5, false, false,
                                   "family-wise false-discovery probability"};

// The interval as text for bounds that are not a quantity's (an integer parameter's, say).
std::string range_text(double lo, double hi, bool lo_open = false, bool hi_open = false);
std::string range_text(std::int64_t lo, std::int64_t hi);

// The one wording of a range error: "mu_s = 11 is outside the allowed range [0, 10]".
// `value` is written as given (a number's shortest text, or the raw text of a parameter).
std::string out_of_range_message(std::string_view field, std::string_view value,
                                 std::string_view range);
std::string out_of_range_message(std::string_view field, double value, const InputRange& r);

// A number as the messages write it: 6 significant digits, "nan" and "inf" as such.
std::string number_text(double v);

}  // namespace repose::quantities
