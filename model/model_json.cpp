#include "model/model_json.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace repose::model {
namespace {

using nlohmann::json;

TermKind kind_from(const std::string& s) {
  if (const auto kind = names::parse<TermKind>(s)) return *kind;
  throw std::invalid_argument("form.terms[].kind: '" + s + "' is not one of " +
                              names::joined_names<TermKind>());
}

json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

double number_from(const json& j, const std::string& field) {
  if (j.is_null()) return std::nan("");
  if (!j.is_number()) throw std::invalid_argument(field + ": expected a number");
  return j.get<double>();
}

json range_json(const Range& r) {
  return json::array({r.lo, r.hi});
}

Range range_from(const json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    throw std::invalid_argument(field + ": expected [lo, hi]");
  return Range{j[0].get<double>(), j[1].get<double>()};
}

const json& need(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key))
    throw std::invalid_argument(where + ": missing field '" + key + "'");
  return j.at(key);
}

std::vector<std::string> names_where(const Form& form, const std::vector<bool>& flags) {
  std::vector<std::string> out;
  const auto names = parameter_names(form);
  for (std::size_t i = 0; i < flags.size() && i < names.size(); ++i)
    if (flags[i]) out.push_back(names[i]);
  return out;
}

std::vector<bool> flags_from(const Form& form, const json& j, const std::string& field) {
  std::vector<bool> flags(parameter_count(form), false);
  if (j.is_null()) return flags;
  if (!j.is_array()) throw std::invalid_argument(field + ": expected an array of names");
  for (const json& n : j) {
    const int i = n.is_string() ? parameter_index(form, n.get<std::string>()) : -1;
    if (i < 0) throw std::invalid_argument(field + ": unknown parameter " + n.dump());
    flags[static_cast<std::size_t>(i)] = true;
  }
  return flags;
}

json rests_on_json(const std::vector<Basis>& bases) {
  json out = json::array();
  for (const Basis& b : bases) out.push_back({{"preset", b.preset}, {"runs", b.runs}, {"role", b.role}});
  return out;
}

std::vector<Basis> rests_on_from(const json& j) {
  if (!j.is_array()) throw std::invalid_argument("model.rests_on: expected an array");
  std::vector<Basis> out;
  for (const json& e : j) {
    const json& runs = need(e, "runs", "model.rests_on");
    if (!runs.is_number_unsigned())
      throw std::invalid_argument("model.rests_on.runs: expected a count");
    out.push_back({need(e, "preset", "model.rests_on").get<std::string>(), runs.get<std::size_t>(),
                   e.value("role", std::string())});
  }
  return out;
}

}  // namespace

json form_to_json(const Form& form) {
  json terms = json::array();
  for (const Term& t : form.terms) {
    json jt = {
        {"coefficient", t.coefficient}, {"kind", names::name_of(t.kind)}, {"x", t.x}, {"x0", t.x0}};
    if (!t.y.empty()) {  // the two-variable kinds
      jt["y"] = t.y;
      jt["y0"] = t.y0;
      jt["offset"] = t.offset;
    }
    terms.push_back(jt);
  }
  return {{"name", form.name},
          {"version", form.version},
          {"expression", describe(form)},
          {"parameters", parameter_names(form)},
          {"terms", terms}};
}

Form form_from_json(const json& j) {
  Form f;
  f.name = need(j, "name", "form").get<std::string>();
  f.version = need(j, "version", "form").get<int>();
  if (j.contains("terms")) {
    const json& terms = j.at("terms");
    if (!terms.is_array()) throw std::invalid_argument("form.terms: expected an array");
    for (const json& jt : terms) {
      Term t;
      t.coefficient = need(jt, "coefficient", "form.terms[]").get<std::string>();
      t.kind = kind_from(need(jt, "kind", "form.terms[]").get<std::string>());
      t.x = need(jt, "x", "form.terms[]").get<std::string>();
      t.x0 = jt.value("x0", 0.0);
      t.y = jt.value("y", std::string());
      t.y0 = jt.value("y0", 0.0);
      t.offset = jt.value("offset", 0.0);
      f.terms.push_back(t);
    }
  }
  if (const std::string why = validate(f); !why.empty())
    throw std::invalid_argument("form: " + why);
  return f;
}

json model_to_json(const Model& m) {
  const auto names = parameter_names(m.form);
  const Eigen::VectorXd se = m.std_errors();
  json coef = json::object(), err = json::object();
  for (std::size_t i = 0; i < names.size(); ++i) {
    coef[names[i]] = m.params[static_cast<Eigen::Index>(i)];
    err[names[i]] = number_or_null(se[static_cast<Eigen::Index>(i)]);
  }
  json cov = json::array();
  for (Eigen::Index r = 0; r < m.covariance.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < m.covariance.cols(); ++c)
      row.push_back(number_or_null(m.covariance(r, c)));
    cov.push_back(row);
  }
  json cov_dom = json::object();
  for (const auto& [name, r] : m.domain.covariates) cov_dom[name] = range_json(r);
  const FitStats& s = m.stats;
  return {{"model", m.name},
          {"form", form_to_json(m.form)},
          {"coefficients", coef},
          {"stderr", err},
          {"covariance", cov},
          {"fixed", names_where(m.form, m.fixed)},
          {"at_bound", names_where(m.form, m.at_bound)},
          {"n", s.n},
          {"dof", s.dof},
          {"chi2", number_or_null(s.chi2)},
          {"chi2_dof", number_or_null(s.chi2_dof)},
          {"rmse_deg", number_or_null(s.rmse_deg)},
          {"residual_sd_deg", m.residual_sd_deg},
          {"stderr_scaled", s.stderr_scaled},
          {"weighted", s.weighted},
          {"regularised", s.regularised},
          {"prior", s.prior},
          {"converged", s.converged},
          {"iterations", s.iterations},
          {"message", s.message},
          {"fill_sd_deg", s.fill_sd_deg},
          {"error_model", s.error_model},
          {"domain",
           {{"froude", range_json(m.domain.froude)},
            {"mu_s", range_json(m.domain.mu_s)},
            {"mu_r", range_json(m.domain.mu_r)},
            {"drum_diameter_m", range_json(m.domain.drum_diameter_m)},
            {"covariates", cov_dom}}},
          {"provenance", m.provenance},
          {"rests_on", rests_on_json(m.rests_on)}};
}

Model model_from_json(const json& j) {
  if (!j.is_object()) throw std::invalid_argument("model: expected a JSON object");
  Model m;
  m.name = j.value("model", std::string("file"));
  m.form = form_from_json(need(j, "form", "model"));
  const auto names = parameter_names(m.form);
  const Eigen::Index np = static_cast<Eigen::Index>(names.size());
  const json& coef = need(j, "coefficients", "model");
  m.params.resize(np);
  for (Eigen::Index i = 0; i < np; ++i) {
    const std::string& n = names[static_cast<std::size_t>(i)];
    const json& v = need(coef, n.c_str(), "model.coefficients");
    if (!v.is_number()) throw std::invalid_argument("model.coefficients." + n + ": not a number");
    m.params[i] = v.get<double>();
  }
  m.covariance = Eigen::MatrixXd::Zero(np, np);
  if (j.contains("covariance")) {
    const json& cov = j.at("covariance");
    if (!cov.is_array() || cov.size() != static_cast<std::size_t>(np))
      throw std::invalid_argument("model.covariance: expected a " + std::to_string(np) + "x" +
                                  std::to_string(np) + " array");
    for (Eigen::Index r = 0; r < np; ++r) {
      const json& row = cov[static_cast<std::size_t>(r)];
      if (!row.is_array() || row.size() != static_cast<std::size_t>(np))
        throw std::invalid_argument("model.covariance: row " + std::to_string(r) +
                                    " has the wrong size");
      for (Eigen::Index c = 0; c < np; ++c) {
        const double v = number_from(row[static_cast<std::size_t>(c)], "model.covariance");
        m.covariance(r, c) = std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
      }
    }
  } else if (j.contains("stderr")) {
    const json& err = j.at("stderr");
    for (Eigen::Index i = 0; i < np; ++i) {
      const std::string& n = names[static_cast<std::size_t>(i)];
      const double se = err.contains(n) ? number_from(err.at(n), "model.stderr." + n) : 0.0;
      m.covariance(i, i) = se * se;
    }
  }
  m.fixed = flags_from(m.form, j.value("fixed", json()), "model.fixed");
  m.at_bound = flags_from(m.form, j.value("at_bound", json()), "model.at_bound");
  m.residual_sd_deg = j.value("residual_sd_deg", 0.0);
  FitStats& s = m.stats;
  s.n = j.value("n", std::size_t{0});
  s.dof = j.value("dof", 0);
  s.chi2 = number_from(j.value("chi2", json()), "model.chi2");
  s.chi2_dof = number_from(j.value("chi2_dof", json()), "model.chi2_dof");
  s.rmse_deg = number_from(j.value("rmse_deg", json()), "model.rmse_deg");
  s.stderr_scaled = j.value("stderr_scaled", false);
  s.weighted = j.value("weighted", true);
  s.regularised = j.value("regularised", false);
  s.prior = j.value("prior", std::string());
  s.converged = j.value("converged", false);
  s.iterations = j.value("iterations", 0);
  s.message = j.value("message", std::string());
  s.fill_sd_deg = j.value("fill_sd_deg", 0.0);
  s.error_model = j.value("error_model", std::string());
  const json& dom = need(j, "domain", "model");
  m.domain.froude = range_from(need(dom, "froude", "model.domain"), "model.domain.froude");
  m.domain.mu_s = range_from(need(dom, "mu_s", "model.domain"), "model.domain.mu_s");
  m.domain.mu_r = range_from(need(dom, "mu_r", "model.domain"), "model.domain.mu_r");
  if (dom.contains("drum_diameter_m"))
    m.domain.drum_diameter_m =
        range_from(dom.at("drum_diameter_m"), "model.domain.drum_diameter_m");
  if (dom.contains("covariates") && dom.at("covariates").is_object())
    for (const auto& [name, r] : dom.at("covariates").items())
      m.domain.covariates[name] = range_from(r, "model.domain.covariates." + name);
  m.provenance = j.value("provenance", std::string());
  if (j.contains("rests_on")) m.rests_on = rests_on_from(j.at("rests_on"));
  return m;
}

json prediction_to_json(const Prediction& p) {
  return {{"aor_deg", p.aor_deg},
          {"se_mean_deg", p.se_mean_deg},
          {"ci95_deg", json::array({p.ci95_deg[0], p.ci95_deg[1]})},
          {"pi95_deg", json::array({p.pi95_deg[0], p.pi95_deg[1]})},
          {"extrapolation", p.extrapolation},
          {"outside_domain", p.outside_domain}};
}

json calibration_to_json(const Calibration& c, double prior_mu_s) {
  json locus = json::array();
  for (const LocusPoint& p : c.locus)
    locus.push_back(
        {{"mu_s", p.mu_s}, {"mu_r", p.mu_r}, {"mu_r_lo", p.mu_r_lo}, {"mu_r_hi", p.mu_r_hi}});
  json chosen = nullptr;
  if (c.found)
    chosen = {{"mu_s", c.chosen.mu_s},
              {"mu_r", c.chosen.mu_r},
              {"mu_r_ci95", json::array({c.chosen.mu_r_lo, c.chosen.mu_r_hi})},
              {"prior_mu_s", prior_mu_s},
              {"prior_on_locus", c.prior_on_locus}};
  json ff = nullptr;
  if (std::isfinite(c.friction_factor))
    ff = {{"value", c.friction_factor},
          {"se", c.friction_factor_se},
          {"box", range_json(c.friction_factor_box)}};
  return {{"n", c.n},
          {"chi2_min", number_or_null(c.chi2_min)},
          {"dof", c.dof},
          {"separable", c.separable},
          {"found", c.found},
          {"friction_factor", ff},
          {"chosen", chosen},
          {"locus", locus},
          {"identifiability", c.identifiability},
          {"warnings", c.warnings}};
}

json speed_solution_to_json(const SpeedSolution& s) {
  return {{"reachable", s.reachable},
          {"rpm", s.reachable ? json(s.rpm) : json(nullptr)},
          {"froude", s.reachable ? json(s.froude) : json(nullptr)},
          {"rpm_range", range_json(s.rpm_range)},
          {"aor_range_deg", range_json(s.aor_range_deg)},
          {"message", s.message}};
}

}  // namespace repose::model
