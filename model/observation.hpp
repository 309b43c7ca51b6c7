// One drum result or query: the process condition (Froude number, drum diameter), the two friction
// coefficients, the measured angle of repose with its standard deviation, and any further named
// covariates (e.g. `drum_length_m`, `humidity`) that extended model forms may use.
// Angles are in degrees because the paper's coefficients are; everything else is SI.
// Plain value type; safe to share read-only between threads.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace repose::model {

inline constexpr double kGravity = 9.81;             // m/s^2, as in the paper
inline constexpr double kPaperDrumDiameterM = 0.14;  // the paper's drum

// Fr = sqrt(w^2 D / (2 g)), w in rad/s (paper eq. 1).
double froude_from_rpm(double rpm, double drum_diameter_m);
double rpm_from_froude(double froude, double drum_diameter_m);

// The sd [deg] a simulated result is fitted with (Observation::sd_deg): the error of its mean
// when known, else (results stored before that existed) the std of its steady series, floored at
// kMinFitSdDeg so that a flat series does not get infinite weight.
inline constexpr double kMinFitSdDeg = 0.1;
double fit_sd_deg(std::optional<double> sd_of_mean_deg, double series_std_deg);

struct Observation {
  double froude = 0.0;
  double mu_s = 0.0;
  double mu_r = 0.0;
  double aor_deg = 0.0;  // measured (ignored for queries)
  double sd_deg = 1.0;   // standard deviation of aor_deg; weight 1/sd^2 in the fit
  double drum_diameter_m = kPaperDrumDiameterM;
  // The speed as measured, when the data gave rpm: variable("rpm") answers it as given (5, not
  // the 4.999999999999999 of the froude round trip) while it still agrees with froude.
  std::optional<double> rpm;
  std::map<std::string, double, std::less<>> covariates;
};

// The value of a named variable of an observation: "froude", "mu_s", "mu_r",
// "drum_diameter_m", "rpm" (as given, or derived from froude), or a covariate. Empty when the name
// is unknown.
std::optional<double> variable(const Observation& obs, std::string_view name);

// True for the names variable() answers without covariates.
bool is_builtin_variable(std::string_view name);

}  // namespace repose::model
