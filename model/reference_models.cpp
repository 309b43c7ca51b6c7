#include "model/reference_models.hpp"

#include <cmath>

#include "model/design.hpp"

namespace repose::model {
namespace {

// Table 4's fit column is 35.88 (1 + 0.616 Fr) at mu_s = 0.8, mu_r = 0.35.
constexpr double kTable4Scale = 35.88;
constexpr double kTable4B = 0.616;

// The covariance a design with noise sd on every point would give at these parameters.
Eigen::MatrixXd design_covariance(const Form& form, const Eigen::VectorXd& params,
                                  std::span<const Observation> design, double sd) {
  const Eigen::Index np = params.size();
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(np, np);
  Eigen::VectorXd g(np);
  for (const Observation& o : design) {
    evaluate(form, std::span<const double>(params.data(), static_cast<std::size_t>(np)), o,
             std::span<double>(g.data(), static_cast<std::size_t>(np)));
    info.selfadjointView<Eigen::Lower>().rankUpdate(g, 1.0 / (sd * sd));
  }
  info = info.selfadjointView<Eigen::Lower>();
  return info.ldlt().solve(Eigen::MatrixXd::Identity(np, np));
}

Model reference(std::string name, Eigen::VectorXd params, std::string provenance) {
  Model m;
  m.name = std::move(name);
  m.form = base_form();
  m.params = std::move(params);
  const std::vector<Observation> grid = paper_grid();
  m.covariance = design_covariance(m.form, m.params, grid, kPaperNoiseSdDeg);
  m.fixed.assign(kBaseParams, false);
  m.at_bound.assign(kBaseParams, false);
  m.residual_sd_deg = kPaperNoiseSdDeg;
  m.domain = domain_of(grid);
  m.stats.n = grid.size();
  m.stats.dof = static_cast<int>(grid.size() - kBaseParams);
  m.stats.chi2_dof = std::nan("");
  m.stats.chi2 = std::nan("");
  m.stats.rmse_deg = std::nan("");
  m.stats.converged = true;
  m.stats.message = "reference model: covariance assumed (paper grid, sd " +
                    std::to_string(kPaperNoiseSdDeg) + " deg per point), not published";
  m.provenance = std::move(provenance);
  // The paper's sweep: 4 speeds x 20 mu_s x 20 mu_r MercuryDPM runs of its full drum.
  m.rests_on = {{"paper", grid.size(), "fit (the paper's own runs)"}};
  return m;
}

}  // namespace

Eigen::VectorXd paper_coefficients() {
  Eigen::VectorXd p(kBaseParams);
  p << 19.07, 0.82, 0.11, 0.35, 0.02, 1.37;
  return p;
}

std::optional<Model> reference_model(std::string_view name) {
  if (name == "paper")
    return reference(
        "paper", paper_coefficients(),
        "printed coefficients of eq. 3 (a=19.07, b=0.82, c=0.11, d=0.35, e=0.02, f=1.37); they do "
        "not reproduce Table 4's fit column");
  if (name == "paper-table4") {
    Eigen::VectorXd p = paper_coefficients();
    p[0] =
        kTable4Scale / friction_factor(std::span<const double>(p.data(), kBaseParams), 0.8, 0.35);
    p[1] = kTable4B;
    return reference("paper-table4", p,
                     "reproduces Table 4's fit column 35.88(1 + 0.616 Fr) at mu_s=0.8, mu_r=0.35: "
                     "c..f as printed, b=0.616, a=35.88/P(0.8,0.35)");
  }
  return std::nullopt;
}

std::vector<std::string> reference_model_names() {
  return {"paper", "paper-table4"};
}

}  // namespace repose::model
