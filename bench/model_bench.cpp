// Google Benchmark of the AoR model: one prediction with its interval, a batch of 10^6, a
// 1600-point fit (the paper's grid) and a calibration from four speeds.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "model/design.hpp"
#include "model/fit.hpp"
#include "model/invert.hpp"
#include "model/predict.hpp"
#include "model/reference_models.hpp"

namespace {

using namespace repose::model;

std::vector<Observation> queries(std::size_t n) {
  std::vector<Observation> q = sobol_design(n);
  return q;
}

void BM_PredictSingle(benchmark::State& state) {
  const Model m = *reference_model("paper");
  const auto q = queries(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(predict(m, q[i++ & 1023]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PredictSingle);

void BM_PredictBatch(benchmark::State& state) {
  const Model m = *reference_model("paper");
  const auto q = queries(static_cast<std::size_t>(state.range(0)));
  std::vector<Prediction> out(q.size());
  for (auto _ : state) {
    predict_batch(m, q, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_PredictBatch)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_FitPaperGrid(benchmark::State& state) {
  const Eigen::VectorXd truth = paper_coefficients();
  std::vector<Observation> data = paper_grid();
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, kPaperNoiseSdDeg);
  for (Observation& o : data) {
    o.aor_deg = evaluate(base_form(), std::span<const double>(truth.data(), 6), o) + noise(rng);
    o.sd_deg = kPaperNoiseSdDeg;
  }
  for (auto _ : state) benchmark::DoNotOptimize(fit(base_form(), data));
}
BENCHMARK(BM_FitPaperGrid)->Unit(benchmark::kMillisecond);

void BM_CalibrateFourSpeeds(benchmark::State& state) {
  const Model m = *reference_model("paper");
  std::vector<Observation> data;
  const double rpm[] = {5, 10, 20, 30}, aor[] = {37.25, 37.94, 40.28, 42.71},
               sd[] = {0.33, 1.40, 0.67, 0.91};
  for (int i = 0; i < 4; ++i) {
    Observation o;
    o.froude = froude_from_rpm(rpm[i], 0.14);
    o.aor_deg = aor[i];
    o.sd_deg = sd[i];
    data.push_back(o);
  }
  for (auto _ : state) benchmark::DoNotOptimize(calibrate(m, data));
}
BENCHMARK(BM_CalibrateFourSpeeds)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
