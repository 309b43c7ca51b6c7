#include "model/observation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace repose::model {

double froude_from_rpm(double rpm, double drum_diameter_m) {
  const double omega = rpm * 2.0 * std::numbers::pi / 60.0;
  return std::sqrt(omega * omega * drum_diameter_m / (2.0 * kGravity));
}

double rpm_from_froude(double froude, double drum_diameter_m) {
  const double omega = froude * std::sqrt(2.0 * kGravity / drum_diameter_m);
  return omega * 60.0 / (2.0 * std::numbers::pi);
}

double fit_sd_deg(std::optional<double> sd_of_mean_deg, double series_std_deg) {
  return std::max(sd_of_mean_deg.value_or(series_std_deg), kMinFitSdDeg);
}

bool is_builtin_variable(std::string_view name) {
  return name == "froude" || name == "mu_s" || name == "mu_r" || name == "drum_diameter_m" ||
         name == "rpm";
}

std::optional<double> variable(const Observation& obs, std::string_view name) {
  if (name == "froude") return obs.froude;
  if (name == "mu_s") return obs.mu_s;
  if (name == "mu_r") return obs.mu_r;
  if (name == "drum_diameter_m") return obs.drum_diameter_m;
  if (name == "rpm") {
    // The given rpm unless froude or the diameter changed since (a copy moved elsewhere).
    if (obs.rpm && std::abs(froude_from_rpm(*obs.rpm, obs.drum_diameter_m) - obs.froude) <=
                       1e-12 * std::max(obs.froude, 1e-12))
      return *obs.rpm;
    return rpm_from_froude(obs.froude, obs.drum_diameter_m);
  }
  const auto it = obs.covariates.find(name);
  if (it == obs.covariates.end()) return std::nullopt;
  return it->second;
}

}  // namespace repose::model
