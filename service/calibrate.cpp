#include "service/calibrate.hpp"

#include "service/error.hpp"

namespace repose::service {

std::vector<model::Observation> dataset_measurements(const model::MeasurementSet& set,
                                                     const std::vector<std::string>& covariates,
                                                     double default_sd_deg, std::size_t max_rows) {
  if (set.size() > max_rows) {
    throw Error(ErrorKind::kOutOfRange,
                "dataset " + set.name + " has " + std::to_string(set.size()) +
                    " rows; a calibration reads at most " + std::to_string(max_rows),
                "dataset");
  }
  std::vector<model::Observation> measured = set.rows;
  for (model::Observation& o : measured) {
    if (!set.sd_given) o.sd_deg = default_sd_deg;
    for (const auto& c : covariates) {
      if (!model::variable(o, c)) {
        throw Error(ErrorKind::kMalformed,
                    "the model's terms read " + c + ", which dataset " + set.name + " lacks",
                    "dataset");
      }
    }
  }
  return measured;
}

model::Calibration calibrate(const Answering& answering,
                             const std::vector<model::Observation>& measured, double prior_mu_s) {
  model::CalibrateOptions options;
  options.prior_mu_s = prior_mu_s;
  return model::calibrate(answering.active->model, measured, options);
}

}  // namespace repose::service
