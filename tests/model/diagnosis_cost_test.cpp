// What a diagnosis costs and how it stops: diagnosis_cost() counts, before any fit, the tests the
// first step then spends; a diagnosis whose stop token is requested, before or while it runs,
// throws DiagnosisStopped within one fit instead of finishing.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stop_token>
#include <thread>

#include "model/diagnosis.hpp"
#include "model/diagnosis_cost.hpp"
#include "tests/model/diagnosis_synthetic.hpp"

namespace repose::model {
namespace {

using namespace std::chrono_literals;
using testing::make_synthetic;
using testing::SyntheticEffect;
using testing::SyntheticSpec;

MeasurementSet synthetic_set(std::size_t n, SyntheticEffect effect) {
  return measurements_from_columns(make_synthetic({.n = n, .seed = 3, .effect = effect}).columns);
}

TEST(DiagnosisCost, CountsTheTestsTheFirstStepSpends) {
  for (std::size_t n : {16, 40}) {
    const MeasurementSet set = synthetic_set(n, SyntheticEffect::kCovariate);
    for (const Baseline& b : {refit_baseline(), fixed_baseline(refit_baseline().model)}) {
      const DiagnosisCost cost = diagnosis_cost(set, b);
      const DiagnosisReport rep = diagnose(set, b);
      EXPECT_EQ(cost.rows, n);
      EXPECT_EQ(cost.tests, rep.steps.front().tests) << "n " << n << ", " << b.name;
      EXPECT_EQ(cost.row_fits(), n * (cost.tests + n));
    }
  }
}

TEST(DiagnosisCost, FewerCandidatesCostFewerTests) {
  const MeasurementSet set = synthetic_set(30, SyntheticEffect::kNone);
  DiagnosisOptions plain;
  plain.candidates.compounds = false;
  plain.candidates.hinges = false;
  EXPECT_LT(diagnosis_cost(set, refit_baseline(), plain).tests,
            diagnosis_cost(set, refit_baseline()).tests);
}

TEST(DiagnosisStop, AStopRequestedBeforehandFitsNothing) {
  std::stop_source stop;
  stop.request_stop();
  DiagnosisOptions opt;
  opt.stop = stop.get_token();
  const auto started = std::chrono::steady_clock::now();
  EXPECT_THROW(diagnose(synthetic_set(90, SyntheticEffect::kTwoCovariates), refit_baseline(), opt),
               DiagnosisStopped);
  EXPECT_LT(std::chrono::steady_clock::now() - started, 50ms);
}

// Stopped from another thread 10-100 ms into a run of a second or more, the diagnosis ends
// within one fit of 300 rows (well under a millisecond; the bound leaves room for a loaded
// machine), not at the end of its steps.
TEST(DiagnosisStop, AStopRequestedWhileItRunsEndsItWithinOneFit) {
  const MeasurementSet set = synthetic_set(300, SyntheticEffect::kTwoCovariates);
  for (auto delay : {10ms, 40ms, 100ms}) {
    std::stop_source stop;
    DiagnosisOptions opt;
    opt.stop = stop.get_token();
    std::atomic<std::chrono::steady_clock::rep> requested{0};
    std::thread stopper([&] {
      std::this_thread::sleep_for(delay);
      requested = std::chrono::steady_clock::now().time_since_epoch().count();
      stop.request_stop();
    });
    EXPECT_THROW(diagnose(set, refit_baseline(), opt), DiagnosisStopped) << delay.count() << " ms";
    const auto ended = std::chrono::steady_clock::now();
    stopper.join();
    const std::chrono::steady_clock::time_point at{std::chrono::steady_clock::duration(requested)};
    EXPECT_LT(ended - at, 250ms) << "stopped " << delay.count() << " ms into the run";
  }
}

}  // namespace
}  // namespace repose::model
