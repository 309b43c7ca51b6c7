// The calibration use case (POST /v1/calibrate, `repose calibrate`): the friction locus and the
// chosen (mu_s, mu_r) of the answering model from AoR measured at several speeds, given as a
// list (read by the adapter) or as a stored dataset's rows. Pure over its inputs; thread-safe.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model/invert.hpp"
#include "model/measurements.hpp"
#include "service/predict.hpp"

namespace repose::service {

// A stored dataset's rows as the measurements of a calibration, each in its own drum: at most
// `max_rows` (kOutOfRange, field dataset), each row's sd `default_sd_deg` when the set states
// none, and every covariate the model's terms read present (kMalformed naming the first lacking).
std::vector<model::Observation> dataset_measurements(const model::MeasurementSet& set,
                                                     const std::vector<std::string>& covariates,
                                                     double default_sd_deg, std::size_t max_rows);

// The locus of `measured` under the answering model, choosing the point at prior_mu_s.
model::Calibration calibrate(const Answering& answering,
                             const std::vector<model::Observation>& measured, double prior_mu_s);

}  // namespace repose::service
