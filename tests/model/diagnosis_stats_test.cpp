// The distribution tails against Boost.Math (an independent implementation) and textbook
// critical values; the nested comparison against hand-computed F and chi-square statistics.
#include <gtest/gtest.h>

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>

#include "model/diagnosis_stats.hpp"

namespace repose::model {
namespace {

TEST(DiagnosisStats, IncompleteGammaMatchesBoost) {
  for (double a : {0.5, 1.0, 2.5, 7.0, 30.0, 200.0}) {
    for (double x : {0.01, 0.3, 1.0, 2.0, 5.0, 12.0, 40.0, 250.0}) {
      const double want = boost::math::gamma_q(a, x);
      EXPECT_NEAR(regularized_gamma_q(a, x), want, 1e-12 + 1e-10 * want) << a << " " << x;
    }
  }
}

TEST(DiagnosisStats, IncompleteBetaMatchesBoost) {
  for (double a : {0.5, 1.0, 3.0, 12.5, 60.0}) {
    for (double b : {0.5, 2.0, 9.0, 45.0}) {
      for (double x : {0.001, 0.1, 0.35, 0.5, 0.8, 0.999}) {
        const double want = boost::math::ibeta(a, b, x);
        EXPECT_NEAR(regularized_beta(a, b, x), want, 1e-12 + 1e-10 * want)
            << a << " " << b << " " << x;
      }
    }
  }
}

TEST(DiagnosisStats, TextbookCriticalValues) {
  EXPECT_NEAR(chi2_sf(3.841458820694124, 1), 0.05, 1e-9);
  EXPECT_NEAR(chi2_sf(9.487729036781154, 4), 0.05, 1e-9);
  EXPECT_NEAR(f_sf(161.4476387, 1, 1), 0.05, 1e-7);
  EXPECT_NEAR(f_sf(4.964602744, 1, 10), 0.05, 1e-7);
  EXPECT_DOUBLE_EQ(chi2_sf(0.0, 3), 1.0);
  EXPECT_DOUBLE_EQ(f_sf(0.0, 2, 5), 1.0);
}

TEST(DiagnosisStats, TailsMatchBoostDistributions) {
  for (double dof : {1.0, 2.0, 3.0, 17.0}) {
    boost::math::chi_squared chi(dof);
    for (double x : {0.2, 1.0, 3.05, 8.0, 30.0}) {
      EXPECT_NEAR(chi2_sf(x, dof), boost::math::cdf(boost::math::complement(chi, x)), 1e-11);
    }
  }
  for (double d2 : {1.0, 4.0, 27.0, 300.0}) {
    boost::math::fisher_f f(1.0, d2);
    for (double x : {0.1, 1.0, 4.0, 20.0, 300.0}) {
      EXPECT_NEAR(f_sf(x, 1.0, d2), boost::math::cdf(boost::math::complement(f, x)), 1e-11);
    }
  }
}

TEST(DiagnosisStats, NestedComparisonByHand) {
  // chi2 40 -> 20 with one extra parameter on 23 points, 3 parameters in the larger model.
  const NestedComparison c = compare_nested(40.0, 2, 20.0, 3, 23);
  EXPECT_NEAR(c.f_statistic, 20.0 / (20.0 / 20.0), 1e-12);
  EXPECT_NEAR(c.f_p_value, f_sf(20.0, 1, 20), 1e-15);
  EXPECT_NEAR(c.lr_p_value, chi2_sf(20.0, 1), 1e-15);
  EXPECT_NEAR(c.delta_bic, 23 * std::log(20.0 / 40.0) + std::log(23.0), 1e-12);
  // A saturated larger model gives no evidence at all.
  EXPECT_DOUBLE_EQ(compare_nested(5.0, 3, 0.0, 4, 4).f_p_value, 1.0);
  EXPECT_THROW(compare_nested(5.0, 3, 1.0, 3, 10), std::invalid_argument);
}

}  // namespace
}  // namespace repose::model
