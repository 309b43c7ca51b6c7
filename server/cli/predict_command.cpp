// `repose predict --mu-s X --mu-r X --rpm X [--drum-diameter-m D] [--particle-d50-m d]
// [--model paper|paper-table4|FILE] [--json]`: the AoR with a 95 % interval for the mean
// (ci95_deg) and for a new observation (pi95_deg), whether the query extrapolates beyond the
// model's fitted domain, and at another drum what the prediction rests on (service/scale_up.hpp).
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/model_json.hpp"
#include "model/predict.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/model_source.hpp"
#include "server/cli/range_check.hpp"
#include "service/scale_up.hpp"

namespace repose::cli {
namespace {

struct PredictArgs {
  double mu_s = 0, mu_r = 0, rpm = 0;
  double diameter_m = model::kPaperDrumDiameterM;
  std::optional<double> particle_d50_m;
  std::string model = "paper";
  std::vector<std::string> covariates;
  bool json = false;
};

void run(const PredictArgs& a) {
  const model::Model m = load_model(a.model);
  model::Observation q;
  q.mu_s = a.mu_s;
  q.mu_r = a.mu_r;
  q.drum_diameter_m = a.diameter_m;
  q.froude = model::froude_from_rpm(a.rpm, a.diameter_m);
  for (const std::string& kv : a.covariates) {
    const auto eq = kv.find('=');
    double v = 0;
    try {
      if (eq == std::string::npos || eq == 0) throw std::invalid_argument(kv);
      std::size_t used = 0;
      v = std::stod(kv.substr(eq + 1), &used);
      if (used != kv.size() - eq - 1 || !std::isfinite(v)) throw std::invalid_argument(kv);
    } catch (const std::exception&) {
      throw std::invalid_argument("--covariate '" + kv + "': expected NAME=NUMBER");
    }
    q.covariates[kv.substr(0, eq)] = v;
  }
  model::Prediction p = model::predict(m, q);
  if (const std::string why = model::physical_check(&p, q.froude); !why.empty()) {
    throw std::invalid_argument("no prediction: " + why);
  }
  // The model's runs are the paper preset's (a fitted model's file does not say whose particles
  // it was fitted to).
  const auto scale = service::scale_up(service::scale_up_basis(m, "paper"), q, a.particle_d50_m);
  if (a.json) {
    nlohmann::json j = model::prediction_to_json(p);
    j["model"] = m.name;
    j["mu_s"] = a.mu_s;
    j["mu_r"] = a.mu_r;
    j["rpm"] = a.rpm;
    j["froude"] = q.froude;
    j["drum_diameter_m"] = a.diameter_m;
    j["intervals"] =
        "ci95_deg: mean AoR (delta method); pi95_deg: a new observation (adds residual scatter " +
        std::to_string(m.residual_sd_deg) + " deg)";
    j["scale_up"] = nullptr;
    if (scale) {
      nlohmann::json extrapolated = nlohmann::json::array();
      if (scale->drum_outside) extrapolated.push_back("drum_diameter_m");
      if (scale->d_over_d50_outside) extrapolated.push_back("d_over_d50");
      const char* warning = service::scale_up_warning(*scale);
      j["scale_up"] = {
          {"basis", "froude_similarity"},
          {"extrapolated", extrapolated},
          {"model_drum_diameter_m", scale->model_drum_diameter_m},
          {"diameter_ratio", scale->diameter_ratio},
          {"model_drum_rpm", scale->model_drum_rpm},
          {"model_d_over_d50", scale->model_d_over_d50},
          {"d_over_d50", scale->d_over_d50 ? nlohmann::json(*scale->d_over_d50) : nullptr},
          {"warning", *warning ? nlohmann::json(warning) : nullptr}};
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout.precision(4);
  std::cout << "AoR " << p.aor_deg << " deg (model " << m.name << ", Fr " << q.froude << ")\n"
            << "  95% CI of the mean   [" << p.ci95_deg[0] << ", " << p.ci95_deg[1] << "] deg\n"
            << "  95% PI new result    [" << p.pi95_deg[0] << ", " << p.pi95_deg[1] << "] deg\n";
  if (p.extrapolation) {
    std::cout << "  extrapolation: outside the fitted domain in";
    for (const std::string& v : p.outside_domain) std::cout << " " << v;
    std::cout << "\n";
  }
  if (scale) {
    std::cout << "  scale-up: Froude similarity, as at " << scale->model_drum_rpm << " rpm in the "
              << scale->model_drum_diameter_m << " m drum of the model's runs (D x "
              << scale->diameter_ratio << "); D/d50 " << scale->model_d_over_d50
              << " in the runs";
    if (scale->d_over_d50) std::cout << ", " << *scale->d_over_d50 << " here";
    std::cout << "\n";
    if (const char* w = service::scale_up_warning(*scale); *w)
      std::cout << "  warning: " << w << "\n";
  }
}

}  // namespace

void add_predict_command(CLI::App& app) {
  auto a = std::make_shared<PredictArgs>();
  CLI::App* cmd = app.add_subcommand("predict", "Predict the dynamic AoR with 95% intervals");
  // The same ranges as HTTP predictions and job specs (quantities/input_ranges.hpp).
  cmd->add_option("--mu-s", a->mu_s, "sliding friction coefficient")
      ->required()
      ->check(in_range(quantities::kMuS));
  cmd->add_option("--mu-r", a->mu_r, "rolling friction coefficient")
      ->required()
      ->check(in_range(quantities::kMuR));
  cmd->add_option("--rpm", a->rpm, "drum speed in rpm")
      ->required()
      ->check(in_range(quantities::kRpm));
  cmd->add_option("--drum-diameter-m,--diameter-m", a->diameter_m,
                  "drum diameter in m (default 0.14; --diameter-m is a deprecated alias)")
      ->check(in_range(quantities::kDrumDiameterM));
  cmd->add_option("--particle-d50-m", a->particle_d50_m,
                  "the powder's volume median particle diameter in m: the scale-up compares "
                  "D/d50 with the model's runs'")
      ->check(in_range(quantities::kParticleD50M));
  cmd->add_option("--model", a->model,
                  "paper (default), paper-table4, a model JSON file, or the service's "
                  "http://HOST:PORT/v1/model?preset=P");
  cmd->add_option("--covariate", a->covariates,
                  "NAME=VALUE for a covariate an extended model form uses (repeatable)");
  cmd->add_flag("--json", a->json, "print JSON");
  cmd->callback([a] {
    try {
      run(*a);
    } catch (const std::exception& e) {
      std::cerr << "repose predict: " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace repose::cli
