// A bridge from a cheap preset to a faithful one: the faithful model long before the faithful
// study ends. The cheap preset's fit (many runs: the shape of the speed and friction dependence)
// is corrected on the faithful preset's runs (few). Its level is always refit, since presets that
// scale the particles differ in level by construction, in whichever of two one-parameter forms
// cross-validates better on the faithful runs: a scale (`a` refit) or a shift (an offset term
// `k_level` [deg]). Any further correction is chosen by the closed loop's forward selection under
// its guards (diagnosis.hpp: Bonferroni F-test, penalised BIC, cross-validated gain, fragility),
// with freeing the scale or the speed slope `b` among the candidates. The bridged model's covariance holds the cheap fit's covariance, propagated
// through the correction, beside the correction's own, so its intervals carry both. Angles in
// degrees. Pure functions; thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "model/diagnosis.hpp"
#include "model/fitted_model.hpp"
#include "model/measurements.hpp"

namespace repose::model {

struct BridgeReport {
  Model model;                // answers for the faithful preset; rests_on names both presets
  DiagnosisReport selection;  // how the correction was chosen, on the faithful runs
  // Eq. 3 refit to the faithful runs alone, with the same cross-validation: the alternative the
  // bridge must beat (cv_rmse_deg infinite when the runs are too few to refit it).
  ErrorFigures direct;
  bool preferred = false;  // the bridge's cross-validated RMSE is below the direct fit's
  std::string level;       // "scale" or "shift": the level form chosen
  double scale_cv_rmse_deg = 0.0;  // cross-validated RMSE of each level form alone
  double shift_cv_rmse_deg = 0.0;
};

// Smallest number of faithful runs a bridge is built from: the level, one correction
// coefficient and one to spare.
inline constexpr std::size_t kMinBridgeRuns = 3;

// `cheap` is the cheap preset's fitted model (its rests_on names its runs); `faithful` the
// faithful preset's runs (sd_deg as each run states it, widened by the fill-to-fill error when
// the replicates disagree, as fit_with_fill_error does). Throws MeasurementError below
// kMinBridgeRuns runs and DiagnosisStopped as diagnose() does.
BridgeReport bridge(const Model& cheap, const MeasurementSet& faithful,
                    const std::string& faithful_preset, const DiagnosisOptions& options = {});

// The learning curve of a bridge: for each size N, `repeats` random subsets of N faithful runs
// (seeded), each used to build the bridge and, alone, to refit eq. 3 (regularised toward the
// paper's coefficients when N cannot determine it); both are scored on the faithful runs left
// out. Figures are means over the repeats.
struct LearningPoint {
  std::size_t runs = 0;
  int repeats = 0;
  double bridge_rmse_deg = 0.0;   // held-out RMSE of the bridged model, mean over repeats
  double bridge_worst_deg = 0.0;  // the worst repeat
  double direct_rmse_deg = 0.0;   // held-out RMSE of eq. 3 fitted to the N runs alone
  double direct_worst_deg = 0.0;
  double terms_mean = 0.0;  // correction coefficients beyond the level, mean over repeats
};
std::vector<LearningPoint> bridge_learning_curve(const Model& cheap, const MeasurementSet& faithful,
                                                 std::span<const std::size_t> sizes, int repeats,
                                                 std::uint64_t seed);

}  // namespace repose::model
