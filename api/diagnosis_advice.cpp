#include "api/diagnosis_advice.hpp"

#include <cmath>
#include <cstdio>

#include "service/closed_loop/diagnosis_json.hpp"
#include "model/model_json.hpp"

namespace repose::api {
namespace {

using nlohmann::json;
using service::error_figures_to_json;

std::string num(double v, const char* format = "%.3g") {
  char text[32];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

std::string deg(double v) {
  return num(v, "%.2f") + " deg";
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

// The body that names what was diagnosed: {"dataset": N} or {"results": P}, and the preset.
json data_body(const DiagnosisSubject& s) {
  json body = s.dataset ? json{{"dataset", *s.dataset}} : json{{"results", *s.results}};
  body["preset"] = s.preset;
  return body;
}

std::string body_text(const json& body) {
  return body.dump();
}

// How the serving model does, in words.
std::string serving_text(const DiagnosisSubject& s, const model::Assessment& a) {
  if (!a.unavailable.empty())
    return "The model that answers preset " + s.preset + " (version " +
           std::to_string(s.serving_version) +
           ") cannot be compared with these data: " + a.unavailable;
  const model::ErrorFigures& f = a.serving;
  std::string t = "Against the model that answers preset " + s.preset + " (version " +
                  std::to_string(s.serving_version) + ") these " +
                  std::to_string(f.residuals_deg.size()) + " rows show a bias of " +
                  deg(f.bias_deg) + " (+- " + deg(a.bias_se_deg) + ") and an RMSE of " +
                  deg(f.rmse_deg);
  if (f.chi2_p_value)
    t += " (chi-square p " + num(*f.chi2_p_value) +
         (*f.chi2_p_value < 0.05 ? ": beyond their stated errors)"
                                 : ": within their stated errors)");
  return t;
}

}  // namespace

json serving_json(const DiagnosisSubject& subject, const model::Assessment& a) {
  if (!a.unavailable.empty()) {
    return {{"model_version", subject.serving_version},
            {"preset", subject.preset},
            {"figures", nullptr},
            {"refit", nullptr},
            {"unavailable", a.unavailable}};
  }
  json figures = error_figures_to_json(a.serving);
  figures["bias_se_deg"] = a.bias_se_deg;
  json refit = nullptr;
  if (a.refit) {
    refit = {{"free_parameters", a.refit->free},
             {"figures", error_figures_to_json(a.refit->figures)},
             {"cv_gain", std::isfinite(a.refit->cv_gain) ? json(a.refit->cv_gain) : json(nullptr)},
             {"f_p_value", a.refit->vs_serving.f_p_value},
             {"model", model::model_to_json(a.refit->model)}};
  }
  return {{"model_version", subject.serving_version},
          {"preset", subject.preset},
          {"figures", figures},
          {"refit", refit},
          {"unavailable", nullptr}};
}

json next_step_json(const DiagnosisSubject& s, const model::DiagnosisReport& rep,
                    const model::Assessment& a, const model::DiagnosisOptions& opt) {
  const std::string serving = serving_text(s, a);
  json body = data_body(s);
  const bool one_material = s.dataset.has_value() && s.one_material;
  const json calibrate = {{"dataset", s.dataset.value_or("")}, {"preset", s.preset}};
  const std::string calibrate_text =
      "calibrate your material's frictions to them with POST /v1/calibrate " + body_text(calibrate);
  if (!rep.effects.empty()) {
    std::vector<std::string> terms;
    bool base_only = true;  // every effect a base parameter set free (scale: a; slope: b)
    for (const auto& e : rep.effects) {
      terms.push_back(e.candidate.adds_term ? e.candidate.term
                                            : "a refit of " + e.candidate.free_parameter + " (" +
                                                  e.candidate.term + ")");
      base_only = base_only && !e.candidate.adds_term;
    }
    json extend_body = body;
    extend_body["baseline"] = s.baseline;
    const std::string found = "The data call for " + joined(terms) + ". " + serving +
                              "; with it the cross-validated RMSE against the " + s.baseline +
                              " baseline falls from " + deg(rep.before.cv_rmse_deg) + " to " +
                              deg(rep.after.cv_rmse_deg) + ". ";
    const std::string adopt = "POST /v1/model/extend " + body_text(extend_body) + " adopts it";
    if (base_only && one_material) {
      // A shifted level or speed slope of one material: its frictions are the first suspect.
      return {{"action", "calibrate"},
              {"advice", found + "If the dataset's frictions are assumed rather than measured, " +
                             calibrate_text + ". If they were measured, " + adopt +
                             " (for every material of preset " + s.preset + ")."},
              {"request", {{"method", "POST"}, {"path", "/v1/calibrate"}, {"body", calibrate}}}};
    }
    return {{"action", "extend"},
            {"advice", found + "Adopt it: " + adopt + "."},
            {"request", {{"method", "POST"}, {"path", "/v1/model/extend"}, {"body", extend_body}}}};
  }
  const std::string none = "No effect beyond the model's form is clearly supported (" +
                           std::to_string(rep.steps.front().tests) + " tests). ";
  if (!a.unavailable.empty()) {
    return {{"action", "none"},
            {"advice", none + serving +
                           ". Give the dataset that column to compare them, or diagnose against "
                           "another baseline (baseline=refit)."},
            {"request", nullptr}};
  }
  const bool better = model::refit_is_better(a, opt);
  const model::RefitAssessment* r = a.refit ? &*a.refit : nullptr;
  std::string refit_text;
  if (better) {
    refit_text =
        "a refit of " + joined(r->free) + " to them predicts better by cross-validation (" +
        deg(a.serving.cv_rmse_deg) + " -> " + deg(r->figures.cv_rmse_deg) + ", F-test p " +
        num(r->vs_serving.f_p_value) + "): POST /v1/model/extend " + body_text(body) + " adopts it";
  }
  // Is the serving model wrong for these data? A bias beyond twice its standard error, a
  // chi-square beyond the stated errors, or a refit that the F test supports.
  const bool biased = a.bias_se_deg > 0 && std::abs(a.serving.bias_deg) > 2.0 * a.bias_se_deg;
  const bool misfit = a.serving.chi2_p_value && *a.serving.chi2_p_value < opt.alpha;
  const bool refit_supported = better && r->vs_serving.f_p_value < opt.alpha;
  const json extend_request = {{"method", "POST"}, {"path", "/v1/model/extend"}, {"body", body}};
  if ((biased || misfit || refit_supported) && one_material) {
    // One material: its frictions are the first suspect, and calibrating them changes no other
    // material's predictions; a refit changes the model for every material.
    return {{"action", "calibrate"},
            {"advice", none + serving +
                           ": the model misses them. If the dataset's frictions "
                           "are assumed rather than measured, " +
                           calibrate_text + "." +
                           (better ? " If they were measured, " + refit_text +
                                         " (for every material of preset " + s.preset + ")."
                                   : std::string())},
            {"request", {{"method", "POST"}, {"path", "/v1/calibrate"}, {"body", calibrate}}}};
  }
  if ((biased || misfit || refit_supported) && better) {
    return {{"action", "refit"},
            {"advice", none + serving + ": the model misses them, and " + refit_text + "."},
            {"request", extend_request}};
  }
  if (biased || misfit) {
    return {{"action", "none"},
            {"advice", none + serving +
                           ": the model misses them, but neither an effect nor a refit of its "
                           "parameters describes them better. Measure more rows, varying the "
                           "quantity you suspect."},
            {"request", nullptr}};
  }
  std::string advice = none + serving + ": the model agrees with these data, nothing to adopt.";
  if (better)
    advice += " The evidence does not ask for it, but " + refit_text + " if you want it anyway.";
  if (one_material) advice += " To fit your material to them exactly, " + calibrate_text + ".";
  return {{"action", "none"}, {"advice", advice}, {"request", nullptr}};
}

}  // namespace repose::api
