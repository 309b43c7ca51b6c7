// The cost limits of a diagnosis (service/diagnose.hpp: GET /v1/diagnosis, POST /v1/model/extend),
// checked before any fit (model/diagnosis_cost.hpp); beyond either it is refused as too costly. At
// the limits a diagnosis takes about 3 s of one core on the 2-core development machine and its
// answer about 2 MB (docs/reliability.md). Counts, no units.
#pragma once

#include <cstddef>

namespace repose::service {

// Candidate tests of the first step: about 28 varying covariates with compounds and hinges.
inline constexpr std::size_t kMaxDiagnosisTests = 2500;
// Rows x (tests + rows): e.g. 200 rows with 20 covariates, or about 480 rows with none.
inline constexpr std::size_t kMaxDiagnosisRowFits = 250000;

}  // namespace repose::service
