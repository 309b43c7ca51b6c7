// The AoR model form as data. The base form is the paper's eq. 3,
//   AoR = a (1 + b Fr) (1 + f mu_s^2 (mu_r + c) / ((mu_s^2 + e)(mu_r + d)))   [deg],
// with parameters named a..f. A form may carry extra multiplicative terms (1 + k * phi), each
// adding one named coefficient k, where phi is built from named observation variables (see
// variable() in observation.hpp), and offset terms, which add k [deg] to the product. Parameter order: a, b, c, d, e, f, then one per term in order.
// Forms are plain values (JSON round trip in model_json.hpp); evaluate() is pure and thread-safe.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "model/observation.hpp"
#include "names/enum_names.hpp"

namespace repose::model {

inline constexpr std::size_t kBaseParams = 6;  // a, b, c, d, e, f
inline constexpr std::size_t kMaxParams = 32;  // base plus at most 26 terms

enum class TermKind {
  kLinear,      // phi = x - x0
  kSquare,      // phi = (x - x0)^2
  kProduct,     // phi = (x - x0) * (y - y0)
  kRatio,       // phi = (x - x0) / (y - y0)
  kHinge,       // phi = max(0, x - x0): no effect below the knee x0, linear above it
  kHingeBelow,  // phi = max(0, x0 - x): the mirror, linear below the knee
  // Couplings of a model input with a hinge in another: phi = max(0, x - x0) (y - y0), resp.
  // max(0, x0 - x) (y - y0), e.g. a speed slope that changes below a friction knee.
  kHingeProduct,
  kHingeBelowProduct,
  // The friction factor's strength as a function of x: f becomes f (1 + k (x - x0)), i.e.
  // phi = (x - x0) (P - 1) / P with P the base form's friction factor (depends on c..f).
  kFrictionSlope,
  // A shift of the whole AoR by k degrees, added after the factors (reads no variable; x is
  // empty): the level difference between presets that scale the particles (bridge.hpp).
  kOffset,
};

// The names a model document (model_json.hpp) writes the term kinds as.
inline constexpr names::EnumName<TermKind> kTermKindNames[] = {
    {TermKind::kLinear, "linear"},
    {TermKind::kSquare, "square"},
    {TermKind::kProduct, "product"},
    {TermKind::kRatio, "ratio"},
    {TermKind::kHinge, "hinge"},
    {TermKind::kHingeBelow, "hinge_below"},
    {TermKind::kHingeProduct, "hinge_product"},
    {TermKind::kHingeBelowProduct, "hinge_below_product"},
    {TermKind::kFrictionSlope, "friction_slope"},
    {TermKind::kOffset, "offset"},
};
static_assert(names::is_dense(kTermKindNames));
constexpr std::span<const names::EnumName<TermKind>> enum_names(TermKind) {
  return kTermKindNames;
}

struct Term {
  std::string coefficient;  // the parameter this term adds, e.g. "k_length"
  TermKind kind = TermKind::kLinear;
  std::string x;  // first variable name
  double x0 = 0.0;
  std::string y;  // second variable name (product, ratio, hinge products)
  double y0 = 0.0;
  // Subtracted from a product's, ratio's or hinge product's value: centring it on the data's mean keeps the term
  // from also acting as a level shift, which a fixed baseline cannot absorb.
  double offset = 0.0;
};

struct Form {
  std::string name = "paper-eq3";
  int version = 1;
  std::vector<Term> terms;
};

// The paper's eq. 3 with no extra terms.
Form base_form();

std::vector<std::string> parameter_names(const Form& form);
std::size_t parameter_count(const Form& form);
// Index of a parameter by name, or -1.
int parameter_index(const Form& form, std::string_view name);

// A readable one-line expression of the form, e.g. for logs and JSON.
std::string describe(const Form& form);

// Checks a form: valid kinds, variable names present, unique non-empty coefficient names that do
// not collide with a..f, at most kMaxParams parameters. Returns an empty string when valid, else
// the reason.
std::string validate(const Form& form);

// The variables the form reads beyond froude, mu_s, mu_r (e.g. covariates used by terms).
std::vector<std::string> extra_variables(const Form& form);

// AoR in degrees. `params` has parameter_count(form) entries. When `grad` is non-empty it must have
// the same size and receives d AoR / d param. Throws std::invalid_argument when a term's variable
// is missing from the observation.
double evaluate(const Form& form, std::span<const double> params, const Observation& obs,
                std::span<double> grad = {});

// The friction factor P(mu_s, mu_r) = 1 + f mu_s^2 (mu_r + c)/((mu_s^2 + e)(mu_r + d)) of the base
// form: what drum runs at several speeds can identify (the speed factor a(1 + b Fr) multiplies it).
double friction_factor(std::span<const double> params, double mu_s, double mu_r);

// True when the form stays a product speed-part x friction-part (no term mixes mu_s or mu_r with a
// speed variable, and no offset shifts the product), so the AoR ratio between speeds does not
// depend on (mu_s, mu_r).
bool speed_separable(const Form& form);

}  // namespace repose::model
