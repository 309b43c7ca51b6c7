// Distribution tails and model-comparison statistics used by the residual diagnosis: the
// chi-square and F upper tails (through the regularised incomplete gamma and beta functions),
// the nested-model F test and Gaussian information criteria. Pure functions; thread-safe.
#pragma once

namespace repose::model {

// Regularised upper incomplete gamma Q(a, x) = Gamma(a, x) / Gamma(a), a > 0, x >= 0.
double regularized_gamma_q(double a, double x);

// Regularised incomplete beta I_x(a, b), a > 0, b > 0, 0 <= x <= 1.
double regularized_beta(double a, double b, double x);

// P(X > x) for X ~ chi-square with `dof` degrees of freedom.
double chi2_sf(double x, double dof);

// P(X > f) for X ~ F(d1, d2).
double f_sf(double f, double d1, double d2);

// Comparison of a nested pair of weighted least-squares fits: the smaller model (chi2_small,
// p_small free parameters) against the larger one (chi2_large, p_large > p_small), both on the
// same n points. The F test needs no knowledge of the absolute measurement error scale, so a
// misstated aor_sd_deg column does not inflate it; the likelihood ratio assumes the stated
// errors are right.
struct NestedComparison {
  double f_statistic = 0.0;
  double f_p_value = 1.0;   // P(F(p_large - p_small, n - p_large) > f_statistic)
  double lr_p_value = 1.0;  // P(chi2(p_large - p_small) > chi2_small - chi2_large)
  double delta_bic = 0.0;   // BIC(large) - BIC(small), Gaussian likelihood with fitted scale
};

NestedComparison compare_nested(double chi2_small, int p_small, double chi2_large, int p_large,
                                int n);

// Gaussian BIC with the error scale profiled out: n ln(chi2 / n) + p ln n (up to a constant).
double gaussian_bic(double chi2, int p, int n);

}  // namespace repose::model
