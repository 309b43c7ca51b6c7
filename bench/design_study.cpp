// The sweep-design comparison of docs/model.md: on synthetic results drawn from the paper's
// coefficients with the paper's noise (0.34 deg), how many simulated points each design needs
// before every fitted coefficient lies within 5 % of the 1600-point grid fit (and stays there
// for the next two sizes). Designs: random subsets of the paper grid, Sobol, Latin hypercube,
// and adaptive (12 Sobol points, then batches of 4 where the prediction variance is largest).
// Usage: design_study [SEEDS] (default 10). Prints a Markdown table.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "model/design.hpp"
#include "model/fit.hpp"
#include "model/reference_models.hpp"

namespace {

using namespace repose::model;

constexpr double kTolerance = 0.05;
constexpr std::size_t kMaxPoints = 600;

// Simulated results at the design points: truth plus noise from `rng`.
void simulate(std::vector<Observation>& pts, std::mt19937_64& rng) {
  static const Eigen::VectorXd truth = paper_coefficients();
  std::normal_distribution<double> noise(0.0, kPaperNoiseSdDeg);
  for (Observation& o : pts) {
    o.aor_deg = evaluate(base_form(), std::span<const double>(truth.data(), 6), o) + noise(rng);
    o.sd_deg = kPaperNoiseSdDeg;
  }
}

// Plain chi-square fit (no prior: a prior toward the truth would flatter small designs), from a
// start away from the truth.
bool within(const std::vector<Observation>& data, const Eigen::VectorXd& reference) {
  FitOptions opt;
  opt.prior_mode = PriorMode::kNever;
  opt.start = Eigen::VectorXd(6);
  *opt.start << 25.0, 0.5, 0.2, 0.5, 0.05, 1.0;
  const Model m = fit(base_form(), data, opt);
  if (!m.stats.converged) return false;
  for (int i = 0; i < 6; ++i)
    if (std::abs(m.params[i] - reference[i]) > kTolerance * std::abs(reference[i])) return false;
  return true;
}

// First n whose fit and the next two sizes' fits are all within tolerance; 0 if none.
std::size_t points_needed(const std::function<std::vector<Observation>(std::size_t)>& design_of,
                          const std::vector<std::size_t>& sizes, const Eigen::VectorXd& ref) {
  int run = 0;
  std::size_t first = 0;
  for (std::size_t n : sizes) {
    if (within(design_of(n), ref)) {
      if (run++ == 0) first = n;
      if (run == 3) return first;
    } else {
      run = 0;
    }
  }
  return 0;
}

struct Row {
  std::string name;
  std::vector<std::size_t> needed;
};

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 10;
  std::vector<std::size_t> sizes;
  for (std::size_t n = 8; n <= kMaxPoints; n += 4) sizes.push_back(n);
  std::vector<Row> rows = {{"grid subset (random)", {}},
                           {"Sobol", {}},
                           {"Latin hypercube", {}},
                           {"adaptive (12 Sobol + 4/step)", {}}};
  for (int s = 1; s <= seeds; ++s) {
    std::mt19937_64 rng(1000 + s);
    std::vector<Observation> grid = paper_grid();
    simulate(grid, rng);
    FitOptions ref_opt;
    ref_opt.prior_mode = PriorMode::kNever;
    const Eigen::VectorXd ref = fit(base_form(), grid, ref_opt).params;

    // Nested designs: each size takes the first n points of one long sequence with fixed noise.
    std::vector<Observation> subset = grid;
    std::shuffle(subset.begin(), subset.end(), rng);
    std::vector<Observation> sobol = sobol_design(kMaxPoints, {}, static_cast<std::uint64_t>(s));
    simulate(sobol, rng);
    auto prefix = [](const std::vector<Observation>& all) {
      return [&all](std::size_t n) {
        return std::vector<Observation>(all.begin(), all.begin() + static_cast<long>(n));
      };
    };
    rows[0].needed.push_back(points_needed(prefix(subset), sizes, ref));
    rows[1].needed.push_back(points_needed(prefix(sobol), sizes, ref));
    rows[2].needed.push_back(points_needed(
        [&](std::size_t n) {
          auto d = latin_hypercube(n, {}, static_cast<std::uint64_t>(s * 7919 + n));
          std::mt19937_64 r(static_cast<std::uint64_t>(s * 104729 + n));
          simulate(d, r);
          return d;
        },
        sizes, ref));

    // Adaptive: grow one design, proposing each batch from the current (auto-regularised) fit.
    std::vector<Observation> adaptive(sobol.begin(), sobol.begin() + 12);
    const std::vector<Observation> pool =
        sobol_design(4096, {}, static_cast<std::uint64_t>(s + 50));
    std::vector<Observation> grown = adaptive;
    while (grown.size() < kMaxPoints) {
      const Model current = fit(base_form(), grown);
      auto next = adaptive_next(current, pool, 4, kPaperNoiseSdDeg);
      simulate(next, rng);
      grown.insert(grown.end(), next.begin(), next.end());
    }
    rows[3].needed.push_back(points_needed(prefix(grown), sizes, ref));
    std::fprintf(stderr, "seed %d done\n", s);
  }
  std::printf("| design | median points | min | max | seeds reaching 5 %% within %zu |\n",
              kMaxPoints);
  std::printf("|---|---|---|---|---|\n");
  for (Row& r : rows) {
    std::vector<std::size_t> ok;
    for (std::size_t n : r.needed)
      if (n > 0) ok.push_back(n);
    std::sort(ok.begin(), ok.end());
    if (ok.empty()) {
      std::printf("| %s | > %zu | - | - | 0/%d |\n", r.name.c_str(), kMaxPoints, seeds);
      continue;
    }
    // Seeds that never reach count as "more than the maximum" when taking the median.
    std::vector<std::size_t> all = ok;
    all.resize(r.needed.size(), kMaxPoints + 1);
    std::sort(all.begin(), all.end());
    const std::size_t med = all[all.size() / 2];
    std::printf("| %s | %s%zu | %zu | %zu | %zu/%d |\n", r.name.c_str(),
                med > kMaxPoints ? "> " : "", std::min(med, kMaxPoints), ok.front(), ok.back(),
                ok.size(), seeds);
  }
  return 0;
}
