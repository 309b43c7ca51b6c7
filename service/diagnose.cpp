#include "service/diagnose.hpp"

#include "model/diagnosis_cost.hpp"
#include "model/reference_models.hpp"
#include "service/diagnosis_limits.hpp"
#include "service/error.hpp"
#include "service/results_dataset.hpp"

namespace repose::service {
namespace {

// refit, paper, paper-table4, or current (the model the preset answers predictions with now).
model::Baseline baseline_of(const std::string& name, const ActiveModel& serving) {
  if (name == "refit") return model::refit_baseline();
  if (name == "current") {
    model::Baseline b = model::fixed_baseline(serving.model);
    b.name = "current";
    return b;
  }
  if (auto m = model::reference_model(name)) return model::fixed_baseline(*m);
  std::string names;
  for (const auto& n : baseline_names()) names += (names.empty() ? "" : ", ") + n;
  throw Error(ErrorKind::kOutOfRange, "baseline must be one of " + names, "baseline");
}

// Refused as too costly, naming both limits, when the diagnosis would exceed either.
void check_cost(const model::DiagnosisCost& cost) {
  if (cost.tests <= kMaxDiagnosisTests && cost.row_fits() <= kMaxDiagnosisRowFits) return;
  throw Error(ErrorKind::kTooCostly,
              "this diagnosis would fit " + std::to_string(cost.tests) + " candidate tests to " +
                  std::to_string(cost.rows) + " rows, about " + std::to_string(cost.row_fits()) +
                  " row-fits (rows x (tests + rows)) per step; this server's limits are " +
                  std::to_string(kMaxDiagnosisTests) + " tests and " +
                  std::to_string(kMaxDiagnosisRowFits) +
                  " row-fits: store a dataset with fewer covariate columns or rows",
              "dataset");
}

// Turns the model library's refusals into the use case's: bad data, a stop.
template <typename Work>
auto guarded(Work work) {
  try {
    return work();
  } catch (const model::MeasurementError& e) {
    throw Error(ErrorKind::kOutOfRange, e.what(), "dataset");
  } catch (const model::DiagnosisStopped&) {
    throw Error(ErrorKind::kCancelled,
                "the diagnosis was stopped before it finished: its client went away or the "
                "server is stopping; nothing was stored, retry");
  }
}

}  // namespace

DiagnosisData results_data(App& app, const std::string& preset) {
  ResultsDataset r = results_dataset(app.store, preset);
  DiagnosisData d;
  d.set = std::move(r.set);
  d.name = d.set.name;
  d.results = preset;
  d.result_ids = std::move(r.result_ids);
  return d;
}

std::vector<std::string> baseline_names() {
  std::vector<std::string> names = {"current", "refit"};
  for (const auto& n : model::reference_model_names()) names.push_back(n);
  return names;
}

Diagnosis diagnose(App& app, const std::string& preset, const std::string& baseline,
                   const model::DiagnosisOptions& opt, const std::function<DiagnosisData()>& read) {
  Diagnosis d;
  d.serving = app.models.get(preset);
  const model::Baseline base = baseline_of(baseline, *d.serving);
  d.data = read();
  d.options = opt;
  d.report = guarded([&] {
    check_cost(model::diagnosis_cost(d.data.set, base, opt));
    return model::diagnose(d.data.set, base, opt);
  });
  // A serving model the data cannot be compared with leaves assessment.unavailable set.
  d.assessment = guarded([&] { return model::assess(d.data.set, d.serving->model, opt); });
  return d;
}

}  // namespace repose::service
