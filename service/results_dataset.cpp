#include "service/results_dataset.hpp"

#include "service/error.hpp"

namespace repose::service {

ResultsDataset results_dataset(storage::Store& store, const std::string& preset) {
  const std::vector<storage::FitRow> rows = store.results().fit_rows(preset);
  if (rows.empty())
    throw Error(ErrorKind::kOutOfRange, "no stored results of preset '" + preset + "' to diagnose");
  model::MeasurementColumns c;
  // Every row has its fitting sd (model::fit_sd_deg is never below kMinFitSdDeg).
  c.numeric_names = {"rpm", "mu_s", "mu_r", "aor_deg", "drum_diameter_m", "aor_sd_deg"};
  c.numeric.assign(c.numeric_names.size(), {});
  ResultsDataset out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const storage::FitRow& r = rows[i];
    c.numeric[0].push_back(r.rpm);
    c.numeric[1].push_back(r.mu_s);
    c.numeric[2].push_back(r.mu_r);
    c.numeric[3].push_back(r.aor_mean_deg);
    c.numeric[4].push_back(r.drum_diameter_m);
    c.numeric[5].push_back(model::fit_sd_deg(r.aor_sd_deg, r.aor_std_deg));
    c.source_line.push_back(i + 1);
    out.result_ids.push_back(r.id);
  }
  try {
    out.set = model::measurements_from_columns(c);
  } catch (const model::MeasurementError& e) {
    throw Error(ErrorKind::kOutOfRange, e.what());
  }
  out.set.name = "results:" + preset;
  return out;
}

}  // namespace repose::service
