// The false-discovery rate of the diagnosis on null sets (noise and unrelated columns only),
// counted over many seeds and sizes, the rate of a false second effect after a true first one,
// and the power on small effects: the whole sequence (every candidate, hinge knees counted, every
// step) must hold the family-wise rate alpha = 0.01 without missing effects of a size the data
// can show.
#include <gtest/gtest.h>

#include <iostream>

#include "model/diagnosis.hpp"
#include "tests/model/diagnosis_synthetic.hpp"

namespace repose::model {
namespace {

using testing::make_synthetic;
using testing::SyntheticEffect;

DiagnosisReport run(const testing::SyntheticSpec& spec) {
  return diagnose(measurements_from_columns(make_synthetic(spec).columns), refit_baseline());
}

bool discovers(const testing::SyntheticSpec& spec) {
  return !run(spec).effects.empty();
}

TEST(DiagnosisFdr, NullSetsStayBelowAlpha) {
  // 240 null sets with 6 unrelated columns (72 candidates, about 190 tests with the hinges'
  // knees). With a true rate of 1 % the count exceeds 6 with probability about 0.01; Bonferroni
  // keeps the real rate under it.
  int discoveries = 0;
  const int sets = 240;
  for (int s = 0; s < sets; ++s) {
    const std::size_t n = s % 3 == 0 ? 8 : (s % 3 == 1 ? 20 : 45);
    discoveries += discovers({.n = n, .seed = 100000u + s});
  }
  std::cout << "false discoveries: " << discoveries << " of " << sets << " null sets\n";
  EXPECT_LE(discoveries, 6) << discoveries << " false discoveries in " << sets << " null sets";
}

TEST(DiagnosisFdr, NoFalseSecondEffectAfterATrueOne) {
  // 120 sets with one 4 % covariate effect: any effect accepted after it is false. At a 1 % rate
  // the count exceeds 4 with probability below 0.01.
  int extra = 0, found = 0;
  const int sets = 120;
  for (int s = 0; s < sets; ++s) {
    const std::size_t n = s % 3 == 0 ? 30 : (s % 3 == 1 ? 60 : 120);
    const DiagnosisReport r =
        run({.n = n, .seed = 300000u + s, .effect = SyntheticEffect::kCovariate});
    found += !r.effects.empty();
    extra += r.effects.size() > 1;
  }
  std::cout << "false second effects: " << extra << " of " << sets << " sets with one effect ("
            << found << " found)\n";
  EXPECT_LE(extra, 4) << extra << " false second effects in " << sets << " sets";
  EXPECT_GE(found, sets - 2);
}

TEST(DiagnosisFdr, SmallCovariateEffectsAreStillFound) {
  // A 2 % effect over the column's range (about +-0.75 deg against 0.35 deg noise) at n = 40.
  int found = 0;
  const int sets = 40;
  for (int s = 0; s < sets; ++s)
    found += discovers(
        {.n = 40, .seed = 200000u + s, .effect = SyntheticEffect::kCovariate, .size = 0.02});
  std::cout << "found: " << found << " of " << sets << " sets with a 2 % effect\n";
  EXPECT_GE(found, 36) << found << " of " << sets;
}

}  // namespace
}  // namespace repose::model
