#include "service/extend.hpp"

#include <cstdio>

#include "service/closed_loop/diagnosis_json.hpp"
#include "service/error.hpp"

namespace repose::service {
namespace {

std::string cv_text(double from, double to) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3g -> %.3g deg", from, to);
  return text;
}

// Why there is nothing to adopt, in words with the numbers.
std::string nothing_to_adopt(const Diagnosis& d, bool allow_refit) {
  const model::Assessment& a = d.assessment;
  std::string why = "nothing to adopt: no effect is clearly supported (" + d.report.verdict + ")";
  if (!allow_refit) {
    why += ", and allow_refit is false";
  } else if (a.refit) {
    why += ", and a refit of the serving model predicts no better by cross-validation (" +
           cv_text(a.serving.cv_rmse_deg, a.refit->figures.cv_rmse_deg) + "; it must fall by " +
           std::to_string(static_cast<int>(d.options.min_cv_gain * 100)) + " %)";
  } else if (!a.unavailable.empty()) {
    why += ", and the serving model cannot be refit to the data: " + a.unavailable;
  } else {
    why += ", and the data cannot refit the serving model";
  }
  return why;
}

}  // namespace

Adoption adopt(App& app, const Diagnosis& d, const std::string& preset, bool allow_refit,
               const nlohmann::json& record) {
  const model::DiagnosisReport& rep = d.report;
  const DiagnosisData& l = d.data;
  const bool effects = !rep.effects.empty();
  const bool refit = !effects && allow_refit && model::refit_is_better(d.assessment, d.options);
  if (!effects && !refit)
    throw Error(ErrorKind::kNoEffect, nothing_to_adopt(d, allow_refit), "dataset");

  // A stored dataset's extension is recorded with it; one fitted to the preset's own results is
  // a model version whose provenance says so (model_extensions rows name a dataset).
  storage::ExtensionRecord ext;
  ext.dataset_id = l.dataset_id.value_or(0);
  ext.baseline = effects ? rep.baseline : "current";
  Adoption out;
  out.adopted = effects ? Adopted::kEffects : Adopted::kRefit;
  if (effects) {
    for (const auto& e : rep.effects) ext.term += (ext.term.empty() ? "" : "+") + e.candidate.term;
    out.model = rep.after_model;
    out.before = record.at("before");
    out.after = record.at("after");
    if (l.results)
      out.model.provenance = "closed loop on the " + std::to_string(rep.n) + " stored results of " +
                             *l.results + ": " + ext.term;
  } else {
    const model::RefitAssessment& r = *d.assessment.refit;
    for (const auto& p : r.free) ext.term += (ext.term.empty() ? "refit(" : ",") + p;
    ext.term += ")";
    out.model = r.model;
    out.before = error_figures_to_json(d.assessment.serving);
    out.after = error_figures_to_json(r.figures);
    out.model.provenance = ext.term + " of version " + std::to_string(d.serving->version) +
                           " (preset " + preset + ") to " + l.name + " (" +
                           std::to_string(l.set.size()) + " rows): cross-validated RMSE " +
                           cv_text(d.assessment.serving.cv_rmse_deg, r.figures.cv_rmse_deg);
  }
  ext.before_json = out.before.dump();
  ext.after_json = out.after.dump();
  ext.diagnosis_json = record.dump();
  out.published = publish_model(app.store, app.models, out.model,
                                {preset, static_cast<std::int64_t>(l.set.size()), l.result_ids,
                                 l.dataset_id ? &ext : nullptr});
  return out;
}

}  // namespace repose::service
