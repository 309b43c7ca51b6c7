#include "model/assessment.hpp"

#include <cmath>

#include "model/diagnosis_fit.hpp"

namespace repose::model {

using namespace diagnosis_detail;

Assessment assess(const MeasurementSet& set, const Model& serving,
                  const DiagnosisOptions& options) {
  Assessment out;
  for (const auto& v : extra_variables(serving.form))
    for (const Observation& o : set.rows)
      if (!variable(o, v)) {
        out.unavailable = "it reads column '" + v + "', which the dataset does not have";
        return out;
      }
  const Folds folds = make_folds(set.rows, options);
  FitSetup fixed;
  fixed.form = serving.form;
  fixed.sd_known = set.sd_given;
  fixed.stop = options.stop;
  out.serving = figures_of(serving, fixed, set.rows, set.sd_given, folds);

  const double n = static_cast<double>(set.size());
  if (set.sd_given) {
    double var = 0.0;
    for (const Observation& o : set.rows) var += o.sd_deg * o.sd_deg;
    out.bias_se_deg = std::sqrt(var) / n;
  } else if (set.size() > 1) {
    double ss = 0.0;
    for (double r : out.serving.residuals_deg)
      ss += (r - out.serving.bias_deg) * (r - out.serving.bias_deg);
    out.bias_se_deg = std::sqrt(ss / (n - 1.0)) / std::sqrt(n);
  }

  FitSetup refit = fixed;
  refit.free = refit_free_parameters(set);
  if (set.size() <= refit.free.size()) return out;
  RefitAssessment r;
  r.free = refit.free;
  try {
    r.model = fit_setup(refit, set.rows, serving, serving.params);
    r.figures = figures_of(r.model, refit, set.rows, set.sd_given, folds);
  } catch (const DiagnosisStopped&) {
    throw;
  } catch (const std::exception&) {
    return out;  // the data cannot refit it (a failed or non-finite fit)
  }
  r.model.name = serving.name + "+refit";
  r.cv_gain =
      out.serving.cv_rmse_deg > 0 ? 1.0 - r.figures.cv_rmse_deg / out.serving.cv_rmse_deg : 0.0;
  r.vs_serving = compare_nested(out.serving.chi2, 0, r.figures.chi2,
                                static_cast<int>(r.free.size()), static_cast<int>(set.size()));
  out.refit = std::move(r);
  return out;
}

bool refit_is_better(const Assessment& a, const DiagnosisOptions& options) {
  return a.refit && std::isfinite(a.refit->figures.cv_rmse_deg) &&
         a.refit->cv_gain >= options.min_cv_gain;
}

}  // namespace repose::model
