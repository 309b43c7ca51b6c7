#include "server/cli/run_summary_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace repose::cli {
namespace {

// v with `digits` significant digits, without an exponent between 1e-3 and 1e6.
std::string sig(double v, int digits) {
  char text[48];
  if (!std::isfinite(v)) return v != v ? "nan" : (v > 0 ? "inf" : "-inf");
  const double a = std::fabs(v);
  if (a != 0.0 && (a < 1e-3 || a >= 1e6)) {
    std::snprintf(text, sizeof text, "%.*e", digits - 1, v);
  } else {
    const int magnitude = a == 0.0 ? 0 : static_cast<int>(std::floor(std::log10(a)));
    const int decimals = std::max(0, digits - 1 - magnitude);
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
  }
  return text;
}

// v at a fixed number of decimals.
std::string fixed(double v, int decimals) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

double number(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : NAN;
}

}  // namespace

std::string run_summary_text(const nlohmann::json& j) {
  const double mean = number(j, "aor_mean_deg");
  const double std_deg = number(j, "aor_std_deg");
  const double sem = number(j, "aor_sd_deg");  // the standard error of the mean
  const double tau = number(j, "aor_tau_s");
  const bool steady = j.value("steady", false);
  std::string out = "AoR " + fixed(mean, 2) + " deg, the mean over " +
                    fixed(number(j, "steady_from_s"), 2) + "-" +
                    fixed(number(j, "steady_to_s"), 2) + " s " +
                    (steady ? "(steady)" : "(NOT steady: the series did not settle)") +
                    ": std of the series " + sig(std_deg, 2) + " deg";
  if (sem > 0.0) {
    out += ", standard error of the mean " + sig(sem, 2) + " deg";
    const double n_eff = (std_deg / sem) * (std_deg / sem);  // window samples / tau in samples
    if (std::isfinite(tau) && tau > 0.0)
      out += " (autocorrelation time " + sig(tau, 2) + " s, about " + fixed(n_eff, 0) +
             " independent samples)";
  }
  out += "\n";
  const double steps = number(j, "steps");
  out += std::to_string(j.value("n_particles", std::int64_t{0})) + " particles, " +
         fixed(steps, 0) + " rotation steps of " + sig(number(j, "dt_s") * 1e6, 3) + " us (" +
         sig(number(j, "sim_time_s"), 3) + " s of rotation in " +
         sig(number(j, "wall_time_s"), 3) + " s wall), " + sig(number(j, "particle_steps_per_s"), 3) +
         " particle-steps/s, bulk density " + sig(number(j, "bulk_density_kg_m3"), 3) +
         " kg/m^3\n";
  return out;
}

}  // namespace repose::cli
