#include "server/cli/fit_bridge.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "model/bridge.hpp"
#include "model/fill_error.hpp"
#include "model/measurements_csv.hpp"
#include "model/model_json.hpp"
#include "service/closed_loop/diagnosis_json.hpp"
#include "server/cli/model_source.hpp"
#include "server/cli/model_text.hpp"
#include "text/csv_table.hpp"

namespace repose::cli {
namespace {

// A results file as a measured dataset, with the preset its `preset` column names (the file's
// name when it has none, or several).
struct Results {
  model::MeasurementSet set;
  std::string preset;
};

Results read_results(const std::string& path) {
  const std::string text = read_text_file(path);
  const model::ResultsCsv csv = model::parse_results_csv(text);
  Results r;
  r.set.name = path;
  r.set.rows = csv.observations;
  r.set.sd_given = csv.has_sd;
  r.set.rpm_given = true;
  r.preset = path;
  const text::CsvTable table = text::CsvTable::parse(
      text, {{"preset", text::ColumnType::kLabel}, {"spec_hash", text::ColumnType::kLabel}});
  if (const int c = table.index("preset"); c >= 0 && table.type(c) == text::ColumnType::kLabel) {
    r.preset = table.label(0, static_cast<std::size_t>(c));
    for (std::size_t i = 1; i < table.rows(); ++i)
      if (table.label(i, static_cast<std::size_t>(c)) != r.preset) r.preset = path;
  }
  return r;
}

void print_curve(const std::vector<model::LearningPoint>& curve, const Results& cheap,
                 const Results& faithful) {
  std::printf(
      "learning curve: held-out RMSE on the %s runs not used, mean (worst) of the repeats\n",
      faithful.preset.c_str());
  std::printf("%6s %8s  %-24s %-24s %s\n", "runs", "repeats",
              ("bridge from " + cheap.preset).c_str(), "eq. 3 alone", "terms beyond the level");
  for (const model::LearningPoint& p : curve)
    std::printf("%6zu %8d  %6.3f (%6.3f) deg       %6.3f (%6.3f) deg       %.2f\n", p.runs,
                p.repeats, p.bridge_rmse_deg, p.bridge_worst_deg, p.direct_rmse_deg,
                p.direct_worst_deg, p.terms_mean);
}

}  // namespace

void run_fit_bridge(const BridgeArgs& a) {
  const Results faithful = read_results(a.faithful_file);
  Results cheap;
  model::Model cheap_fit;
  if (a.cheap_file.ends_with(".json")) {
    // A fitted model (repose fit --out, repose diagnose --out, GET /v1/model saved): its form,
    // extended or not, is the shape.
    cheap_fit = load_model(a.cheap_file);
    cheap.preset = cheap_fit.rests_on.empty() ? a.cheap_file : cheap_fit.rests_on.front().preset;
    if (cheap_fit.rests_on.empty()) cheap_fit.rests_on = {{cheap.preset, cheap_fit.stats.n, "fit"}};
  } else {
    cheap = read_results(a.cheap_file);
    model::FitOptions opt;
    opt.sd_known = cheap.set.sd_given;
    opt.model_name = "fit:" + cheap.preset;
    cheap_fit = model::fit_with_fill_error(model::base_form(), cheap.set.rows, opt);
    cheap_fit.rests_on = {{cheap.preset, cheap.set.size(), "fit"}};
  }

  if (!a.learning_curve.empty()) {
    const auto curve =
        model::bridge_learning_curve(cheap_fit, faithful.set, a.learning_curve, a.repeats, a.seed);
    if (a.json) {
      nlohmann::json j = nlohmann::json::array();
      for (const model::LearningPoint& p : curve)
        j.push_back({{"runs", p.runs},
                     {"repeats", p.repeats},
                     {"bridge_rmse_deg", p.bridge_rmse_deg},
                     {"bridge_worst_deg", p.bridge_worst_deg},
                     {"direct_rmse_deg", p.direct_rmse_deg},
                     {"direct_worst_deg", p.direct_worst_deg},
                     {"terms_mean", p.terms_mean}});
      std::cout << j.dump(2) << "\n";
    } else {
      print_curve(curve, cheap, faithful);
    }
    return;
  }

  const model::BridgeReport b = model::bridge(cheap_fit, faithful.set, faithful.preset);
  nlohmann::json j = model::model_to_json(b.model);
  if (!a.out.empty()) {
    std::ofstream out(a.out);
    out << j.dump(2) << "\n";
    if (!out) throw std::runtime_error("cannot write '" + a.out + "'");
  }
  if (a.json) {
    j["selection"] = {{"verdict", b.selection.verdict},
                      {"bridge", service::error_figures_to_json(b.selection.after)},
                      {"direct", service::error_figures_to_json(b.direct)},
                      {"preferred", b.preferred ? "bridge" : "direct"},
                      {"level", b.level},
                      {"scale_cv_rmse_deg", b.scale_cv_rmse_deg},
                      {"shift_cv_rmse_deg", b.shift_cv_rmse_deg}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  print_model_text(std::cout, b.model);
  std::printf("level: %s (cross-validated RMSE as a scale %.3f deg, as a shift %.3f deg)\n",
              b.level.c_str(), b.scale_cv_rmse_deg, b.shift_cv_rmse_deg);
  std::cout << "correction: " << b.selection.verdict << "\n";
  std::printf("cross-validated RMSE on the %zu %s runs (%s): bridge %.3f deg, eq. 3 alone %s\n",
              faithful.set.size(), faithful.preset.c_str(), b.selection.after.cv_method.c_str(),
              b.selection.after.cv_rmse_deg,
              std::isfinite(b.direct.cv_rmse_deg)
                  ? (std::to_string(b.direct.cv_rmse_deg) + " deg").c_str()
                  : "(too few runs to refit)");
  std::cout << "preferred: " << (b.preferred ? "the bridge" : "eq. 3 alone") << "\n";
}

}  // namespace repose::cli
