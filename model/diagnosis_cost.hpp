// The work a diagnosis (diagnosis.hpp) will do, known before it fits anything, so that a service
// can refuse one that would take too long. Each step of the forward selection fits every
// candidate test (a hinge once per knee) to every row, cross-validates the few that pass the F
// test, and refits its pick without each row in turn (the fragility check); a diagnosis takes up
// to DiagnosisOptions::max_effects steps. So its time grows with rows x (tests + rows), and its
// report's size with tests. Pure function; thread-safe.
#pragma once

#include <cstddef>

#include "model/diagnosis.hpp"

namespace repose::model {

struct DiagnosisCost {
  std::size_t rows = 0;   // rows diagnosed
  std::size_t tests = 0;  // candidate fits of the first step (what its report calls `tests`)
  // Rows fitted in the first step, about: every test on every row, and the pick without each row.
  std::size_t row_fits() const { return rows * (tests + rows); }
};

// Counts the candidates as diagnose() would generate them; throws MeasurementError as it does
// for a covariate restriction naming a missing or constant column.
DiagnosisCost diagnosis_cost(const MeasurementSet& set, const Baseline& baseline,
                             const DiagnosisOptions& options = {});

}  // namespace repose::model
