#include "engine/contact/model.hpp"

#include <cmath>
#include <utility>

namespace repose::engine {
namespace {

// Empty when v is finite and >= 0, else "<name> = <v> must be finite and >= 0".
std::string non_negative(const char* name, double v) {
  if (std::isfinite(v) && v >= 0.0) return {};
  return std::string(name) + " = " + std::to_string(v) + " must be finite and >= 0";
}

}  // namespace

std::string contact_law_label() {
  return std::string(kContactLaw.name) + "/" + std::string(kContactLaw.version);
}

std::string ContactParams::validate() const {
  const std::pair<const char*, double> values[] = {
      {"e_star", e_star}, {"g_star", g_star}, {"gamma_n", gamma_n}, {"gamma_t", gamma_t},
      {"mu_s", mu_s},     {"mu_r", mu_r},     {"eta_r", eta_r}};
  for (const auto& [name, v] : values) {
    std::string error = non_negative(name, v);
    if (!error.empty()) return error;
  }
  return {};
}

std::string ContactTable::validate() const {
  const std::pair<const char*, const ContactParams*> rows[] = {
      {"particle", &particle}, {"cylinder", &cylinder}, {"end_wall", &end_wall}};
  for (const auto& [kind, params] : rows) {
    const std::string error = params->validate();
    if (!error.empty()) return std::string(kind) + ": " + error;
  }
  return {};
}

ContactParams contact_params(double e_star, double g_star, double restitution, double gamma_t,
                             double eta_r, double mu_s, double mu_r) {
  ContactParams p;
  p.e_star = e_star;
  p.g_star = g_star;
  p.gamma_n = damping_ratio_from_restitution(restitution);
  p.gamma_t = gamma_t;
  p.eta_r = eta_r;
  p.sliding_no_slip = std::isinf(mu_s);
  p.mu_s = p.sliding_no_slip ? 0.0 : mu_s;
  p.rolling_no_slip = std::isinf(mu_r);
  p.mu_r = p.rolling_no_slip ? 0.0 : mu_r;
  return p;
}

}  // namespace repose::engine
