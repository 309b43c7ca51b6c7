// Residual diagnosis of a measured dataset against a baseline model, and tracing of the effects
// the baseline lacks. The baseline is either refit to the data (its identifiable parameters:
// `a`, `b` when the speed varies, c..f only when mu_s and mu_r both vary enough) or held fixed
// (`paper`, `paper-table4`, a model file). Effects are accepted one at a time (forward
// selection): at each step every candidate from effects.hpp is fitted as the current model plus
// one coefficient (every earlier coefficient refit with it) and ranked by cross-validated RMSE
// (leave-one-out up to DiagnosisOptions::loo_max_n rows, k-fold above; a candidate whose F-test
// p-value is not below alpha cannot pass and is not cross-validated). The best is accepted only
// when the evidence is clear on every count: its nested F-test p-value against the current model
// times the number of tests spent so far in the whole sequence (Bonferroni, the count growing
// each step; a hinge spends one test per knee) is below alpha, the BIC with a 2 ln(tests)
// penalty falls, the cross-validated RMSE drops by at least min_cv_gain, and without the row
// that supports it most its F-test p-value stays below alpha and its cross-validated RMSE still
// falls (else it is fragile); a compound must also predict better than its two main effects
// together. Rows beyond
// outlier_z robust standard deviations of the final model are listed, and refit without on
// request. On data without an effect the report names none. Pure function of its inputs (uses
// fit.hpp); thread-safe. DiagnosisOptions::stop ends a diagnosis early (DiagnosisStopped).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <vector>

#include "model/baseline.hpp"
#include "model/diagnosis_stats.hpp"
#include "model/effects.hpp"
#include "model/fitted_model.hpp"
#include "model/measurements.hpp"
#include "model/outliers.hpp"

namespace repose::model {

struct DiagnosisOptions {
  double alpha = 0.01;              // family-wise false-discovery probability, whole sequence
  double min_cv_gain = 0.05;        // required relative drop of the cross-validated RMSE
  double simpler_tolerance = 0.02;  // a simpler candidate within this CV margin is preferred
  int max_effects = 4;              // steps of the forward selection, at most
  double outlier_z = 4.0;           // outlier: |residual - median| beyond this many robust sd
  bool exclude_outliers = false;    // diagnose again without the outliers of the first pass
  std::size_t loo_max_n = 30;       // leave-one-out up to this many rows, k-fold above
  int k_folds = 10;
  std::uint64_t fold_seed = 1;  // assignment of rows to folds (k-fold only)
  CandidateOptions candidates;  // scale_held and slope_held are set from the baseline
  // Once stop is requested (from any thread), the next fit throws DiagnosisStopped: a diagnosis
  // stops within one fit (milliseconds for the datasets the service accepts).
  std::stop_token stop;
};

// Thrown by diagnose() and extend_with_fixed_term() when DiagnosisOptions::stop was requested.
class DiagnosisStopped : public std::runtime_error {
 public:
  DiagnosisStopped() : std::runtime_error("the diagnosis was stopped") {}
};

// Error figures of one model on the dataset.
struct ErrorFigures {
  int n_free = 0;                      // free parameters fitted to the data
  int dof = 0;                         // n - n_free
  double rmse_deg = 0.0;               // sqrt(mean residual^2)
  double cv_rmse_deg = 0.0;            // cross-validated RMSE (refit per fold)
  std::string cv_method;               // "loo" or "k-fold(K)"
  double bias_deg = 0.0;               // mean(measured - model)
  double chi2 = 0.0;                   // with the stated aor_sd_deg (unit weights when none)
  std::optional<double> chi2_dof;      // chi2 / dof; empty without sd or when dof <= 0
  std::optional<double> chi2_p_value;  // P(chi2(dof) > chi2); empty likewise
  std::vector<double> residuals_deg;   // measured - model, per row
};

struct CandidateResult {
  EffectCandidate candidate;
  bool fitted = false;  // false: the fit failed (see `failed`)
  // false: F-test p >= alpha, so it cannot be accepted and its cv_rmse_deg is left infinite
  bool cross_validated = false;
  std::string coefficient;  // its name in the extended model
  double value = 0.0;       // its fitted value
  double stderr_value = 0.0;
  ErrorFigures figures;
  NestedComparison vs_baseline;
  double p_bonferroni = 1.0;         // min(1, f_p_value * tests spent up to this step)
  double delta_bic_penalised = 0.0;  // delta_bic + 2 ln(tests spent up to this step)
  double cv_gain = 0.0;              // 1 - cv_rmse / the current model's cv_rmse
  std::size_t tests_total = 1;       // the Bonferroni count it was judged with
  bool clear = false;                // meets every acceptance criterion (fragility included)
  bool fragile = false;              // passed on all rows but not without influential_row
  std::size_t influential_row = 0;   // 1-based row the fragility check dropped (0: none)
  std::string failed;                // the criteria it misses, in words
  Model model;                       // the current model plus this effect, fit on all rows
};

// One step of the forward selection: every remaining candidate against the model so far.
struct DiagnosisStep {
  std::size_t tests = 0;        // tests spent at this step (a hinge counts its knees)
  std::size_t tests_total = 0;  // the Bonferroni count: tests of this and every earlier step
  ErrorFigures start;           // the model the step starts from
  // Best first: the cross-validated by cv_rmse_deg, then the others by F-test p-value.
  std::vector<CandidateResult> candidates;
  std::optional<std::size_t> accepted;  // index into candidates
};

// What is left after the last accepted effect.
struct Remaining {
  std::optional<double> chi2_dof;  // of the final model, with the stated aor_sd_deg (else empty)
  std::optional<double> p_value;   // P(chi2(dof) > chi2) likewise
  bool noise = true;               // chi-square not significant and no candidate left passes
                                   // the Bonferroni F test
  std::string best_rejected;       // the last step's best rejected candidate (empty: none)
  std::string reason;              // why the misfit counts, or why the best was rejected
  std::string verdict;             // "consistent with noise" or "misfit remains: <term>"
};

struct DiagnosisReport {
  std::size_t n = 0;  // rows diagnosed (outliers excluded when exclude_outliers)
  std::string baseline;
  std::vector<std::string> baseline_free;  // parameters refit to the data
  Model baseline_model;
  ErrorFigures before;
  std::vector<DiagnosisStep> steps;      // steps[0] ranks every candidate against the baseline
  std::vector<CandidateResult> effects;  // accepted, in order, each as judged at its step
  ErrorFigures after;                    // the model with every accepted effect, else before
  Model after_model;                     // the extended model, else the baseline model
  Remaining remaining;
  std::vector<Outlier> outliers;           // of the first pass over every row
  std::vector<std::size_t> excluded_rows;  // 1-based rows left out (exclude_outliers)
  std::vector<std::string> skipped_constant;
  std::string verdict;  // the decision in words
};

// The baseline extended by one term whose coefficient is given (e.g. sized from engine runs),
// not fitted to the measurements: the baseline's free parameters are refit with the term held,
// and the figures use the same cross-validation as diagnose(). Every row must carry the term's
// variables. Throws MeasurementError as diagnose() does.
struct FixedExtension {
  Model model;
  ErrorFigures figures;
};
FixedExtension extend_with_fixed_term(const MeasurementSet& set, const Baseline& baseline,
                                      const Term& term, double coefficient,
                                      const DiagnosisOptions& options = {});

// Smallest dataset the diagnosis accepts for this baseline: free parameters + 2.
std::size_t minimum_rows(const MeasurementSet& set, const Baseline& baseline);

// Throws MeasurementError for too few rows (naming the minimum) or a covariate restriction
// that names a missing or constant column.
DiagnosisReport diagnose(const MeasurementSet& set, const Baseline& baseline,
                         const DiagnosisOptions& options = {});

}  // namespace repose::model
