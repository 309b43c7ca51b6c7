#include "model/form.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace repose::model {
namespace {

constexpr const char* kBaseNames[kBaseParams] = {"a", "b", "c", "d", "e", "f"};

bool needs_y(TermKind k) {
  return k == TermKind::kProduct || k == TermKind::kRatio || k == TermKind::kHingeProduct ||
         k == TermKind::kHingeBelowProduct;
}

double lookup(const Observation& obs, const std::string& name) {
  if (const auto v = variable(obs, name)) return *v;
  throw std::invalid_argument("model term needs variable '" + name +
                              "', which the observation does not have");
}

// phi of a term; `fric` is the base form's friction factor P at the observation.
double term_phi(const Term& t, const Observation& obs, double fric) {
  if (t.kind == TermKind::kOffset) return 0.0;  // not a factor: evaluate() adds its coefficient
  const double x = lookup(obs, t.x) - t.x0;
  switch (t.kind) {
    case TermKind::kLinear:
      return x;
    case TermKind::kSquare:
      return x * x;
    case TermKind::kProduct:
      return x * (lookup(obs, t.y) - t.y0) - t.offset;
    case TermKind::kRatio:
      return x / (lookup(obs, t.y) - t.y0) - t.offset;
    case TermKind::kHinge:
      return std::max(0.0, x);
    case TermKind::kHingeBelow:
      return std::max(0.0, -x);
    case TermKind::kHingeProduct:
      return std::max(0.0, x) * (lookup(obs, t.y) - t.y0) - t.offset;
    case TermKind::kHingeBelowProduct:
      return std::max(0.0, -x) * (lookup(obs, t.y) - t.y0) - t.offset;
    case TermKind::kFrictionSlope:
      return x * (fric - 1.0) / fric;
    case TermKind::kOffset:
      break;
  }
  return 0.0;
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string offset_text(const std::string& v, double v0) {
  if (v0 == 0.0) return v;
  if (v0 < 0.0) return "(" + v + " + " + number_text(-v0) + ")";
  return "(" + v + " - " + number_text(v0) + ")";
}

}  // namespace

Form base_form() {
  return Form{};
}

std::vector<std::string> parameter_names(const Form& form) {
  std::vector<std::string> names(std::begin(kBaseNames), std::end(kBaseNames));
  for (const Term& t : form.terms) names.push_back(t.coefficient);
  return names;
}

std::size_t parameter_count(const Form& form) {
  return kBaseParams + form.terms.size();
}

int parameter_index(const Form& form, std::string_view name) {
  for (std::size_t i = 0; i < kBaseParams; ++i)
    if (name == kBaseNames[i]) return static_cast<int>(i);
  for (std::size_t i = 0; i < form.terms.size(); ++i)
    if (name == form.terms[i].coefficient) return static_cast<int>(kBaseParams + i);
  return -1;
}

std::string describe(const Form& form) {
  std::string s = "a*(1 + b*Fr)*(1 + f*mu_s^2*(mu_r + c)/((mu_s^2 + e)*(mu_r + d)))";
  for (const Term& t : form.terms) {
    const std::string x = offset_text(t.x, t.x0);
    std::string phi;
    switch (t.kind) {
      case TermKind::kLinear:
        phi = x;
        break;
      case TermKind::kSquare:
        phi = x + "^2";
        break;
      case TermKind::kProduct:
        phi = offset_text(x + "*" + offset_text(t.y, t.y0), t.offset);
        break;
      case TermKind::kRatio:
        phi = offset_text(x + "/" + offset_text(t.y, t.y0), t.offset);
        break;
      case TermKind::kHinge:
        phi = "max(0, " + t.x + " - " + number_text(t.x0) + ")";
        break;
      case TermKind::kHingeBelow:
        phi = "max(0, " + number_text(t.x0) + " - " + t.x + ")";
        break;
      case TermKind::kHingeProduct:
        phi = offset_text("max(0, " + t.x + " - " + number_text(t.x0) + ")*" +
                              offset_text(t.y, t.y0),
                          t.offset);
        break;
      case TermKind::kHingeBelowProduct:
        phi = offset_text("max(0, " + number_text(t.x0) + " - " + t.x + ")*" +
                              offset_text(t.y, t.y0),
                          t.offset);
        break;
      case TermKind::kFrictionSlope:
        phi = x + "*(1 - 1/P)";
        break;
      case TermKind::kOffset:
        break;
    }
    if (t.kind != TermKind::kOffset) s += "*(1 + " + t.coefficient + "*" + phi + ")";
  }
  for (const Term& t : form.terms)
    if (t.kind == TermKind::kOffset) s += " + " + t.coefficient;
  return s;
}

std::string validate(const Form& form) {
  if (parameter_count(form) > kMaxParams)
    return "form has " + std::to_string(parameter_count(form)) + " parameters; at most " +
           std::to_string(kMaxParams) + " allowed";
  std::set<std::string> seen(std::begin(kBaseNames), std::end(kBaseNames));
  for (const Term& t : form.terms) {
    if (t.coefficient.empty()) return "a term has an empty coefficient name";
    if (!seen.insert(t.coefficient).second)
      return "coefficient name '" + t.coefficient + "' is used twice";
    if (t.kind == TermKind::kOffset) {
      if (!t.x.empty()) return "offset term '" + t.coefficient + "' reads no variable";
      continue;
    }
    if (t.x.empty()) return "term '" + t.coefficient + "' has no variable x";
    if (needs_y(t.kind) && t.y.empty())
      return "term '" + t.coefficient + "' (product/ratio) has no variable y";
    if (!std::isfinite(t.x0) || !std::isfinite(t.y0) || !std::isfinite(t.offset))
      return "term '" + t.coefficient + "' has a non-finite centre";
  }
  return {};
}

std::vector<std::string> extra_variables(const Form& form) {
  std::vector<std::string> out;
  auto add = [&](const std::string& v) {
    if (v.empty() || v == "froude" || v == "mu_s" || v == "mu_r") return;
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  };
  for (const Term& t : form.terms) {
    add(t.x);
    if (needs_y(t.kind)) add(t.y);
  }
  return out;
}

double friction_factor(std::span<const double> p, double mu_s, double mu_r) {
  const double s2 = mu_s * mu_s;
  return 1.0 + p[5] * s2 * (mu_r + p[2]) / ((s2 + p[4]) * (mu_r + p[3]));
}

double evaluate(const Form& form, std::span<const double> p, const Observation& obs,
                std::span<double> grad) {
  const std::size_t nt = form.terms.size();
  if (p.size() != kBaseParams + nt || nt > kMaxParams - kBaseParams ||
      (!grad.empty() && grad.size() != p.size()))
    throw std::invalid_argument("evaluate: parameter or gradient count does not match the form");
  const double a = p[0], b = p[1], c = p[2], d = p[3], e = p[4], f = p[5];
  const double fr = obs.froude;
  const double s2 = obs.mu_s * obs.mu_s;
  const double speed = 1.0 + b * fr;
  const double ratio_s = s2 / (s2 + e);
  const double ratio_r = (obs.mu_r + c) / (obs.mu_r + d);
  const double q = ratio_s * ratio_r;  // friction part without f
  const double fric = 1.0 + f * q;
  double extra = 1.0;
  double shift = 0.0;  // offset terms [deg]
  // Term factors; at most kMaxParams - kBaseParams of them.
  double factors[kMaxParams];
  double phis[kMaxParams];
  for (std::size_t i = 0; i < nt; ++i) {
    phis[i] = term_phi(form.terms[i], obs, fric);
    const bool offset = form.terms[i].kind == TermKind::kOffset;
    factors[i] = offset ? 1.0 : 1.0 + p[kBaseParams + i] * phis[i];
    if (offset) shift += p[kBaseParams + i];
    extra *= factors[i];
  }
  const double base = a * speed * fric;
  const double value = base * extra + shift;
  if (!grad.empty()) {
    grad[0] = speed * fric * extra;
    grad[1] = a * fr * fric * extra;
    // d AoR / dP: the friction factor P enters directly and through friction-slope terms.
    double dvalue_dfric = a * speed * extra;
    for (std::size_t i = 0; i < nt; ++i) {
      // d/dk_i of base * prod_j factors_j = base * phi_i * prod_{j != i} factors_j
      double others = 1.0;
      for (std::size_t j = 0; j < nt; ++j)
        if (j != i) others *= factors[j];
      grad[kBaseParams + i] =
          form.terms[i].kind == TermKind::kOffset ? 1.0 : base * phis[i] * others;
      if (form.terms[i].kind == TermKind::kFrictionSlope) {
        // phi_i = (x - x0)(1 - 1/P): d phi_i / dP = (x - x0) / P^2.
        const double x = lookup(obs, form.terms[i].x) - form.terms[i].x0;
        dvalue_dfric += base * others * p[kBaseParams + i] * x / (fric * fric);
      }
    }
    grad[2] = dvalue_dfric * f * ratio_s / (obs.mu_r + d);
    grad[3] = -dvalue_dfric * f * ratio_s * ratio_r / (obs.mu_r + d);
    grad[4] = -dvalue_dfric * f * ratio_r * s2 / ((s2 + e) * (s2 + e));
    grad[5] = dvalue_dfric * q;
  }
  return value;
}

bool speed_separable(const Form& form) {
  auto is_speed = [](const std::string& v) {
    return v == "froude" || v == "rpm" || v == "drum_diameter_m";
  };
  auto is_friction = [](const std::string& v) { return v == "mu_s" || v == "mu_r"; };
  for (const Term& t : form.terms) {
    if (t.kind == TermKind::kOffset) return false;
    const bool two = needs_y(t.kind);
    const bool speed = is_speed(t.x) || (two && is_speed(t.y));
    // A friction slope scales the friction factor, so it reads mu_s and mu_r.
    const bool friction = is_friction(t.x) || (two && is_friction(t.y)) ||
                          t.kind == TermKind::kFrictionSlope;
    if (speed && friction) return false;
  }
  return true;
}

}  // namespace repose::model
