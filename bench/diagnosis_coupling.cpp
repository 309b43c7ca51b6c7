// The speed-friction couplings of issue 32 on generated study-shaped results
// (tests/model/coupling_synthetic.hpp: 48-64 runs, the study's design, 0.1-0.3 deg scatter):
// the false-effect rate on sets drawn from eq. 3 itself, and how often a known coupling through
// mu_s or through mu_r is found, with the first accepted term named and the cross-validated RMSE
// before and after. Usage: diagnosis_coupling [NULL_SETS] [COUPLED_SETS] (defaults 400, 40).
// Prints Markdown.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "model/diagnosis.hpp"
#include "tests/model/coupling_synthetic.hpp"

namespace {

using namespace repose::model;
using testing::Coupling;
using testing::make_study_set;

bool names(const CandidateResult& e, const std::string& v) {
  for (const auto& x : e.candidate.variables)
    if (x == v) return true;
  return false;
}

struct Tally {
  int sets = 0, with_effect = 0, named = 0;
  double cv_before = 0.0, cv_after = 0.0;
  std::map<std::string, int> first;
};

Tally run(Coupling coupling, int sets, std::uint64_t seed0) {
  Tally t;
  const std::string want = coupling == Coupling::kMuS ? "mu_s" : "mu_r";
  for (int i = 0; i < sets; ++i) {
    const std::size_t n = 48 + static_cast<std::size_t>(i % 17);  // 48..64
    const auto set = measurements_from_columns(make_study_set(
        {.n = n, .seed = seed0 + static_cast<std::uint64_t>(i), .coupling = coupling}));
    const DiagnosisReport r = diagnose(set, refit_baseline());
    ++t.sets;
    t.cv_before += r.before.cv_rmse_deg;
    t.cv_after += r.after.cv_rmse_deg;
    if (r.effects.empty()) {
      ++t.first["none"];
      continue;
    }
    ++t.with_effect;
    ++t.first[r.effects.front().candidate.term];
    bool found = false;
    for (const auto& e : r.effects) found = found || (names(e, "froude") && names(e, want));
    t.named += found;
  }
  return t;
}

void print(const char* name, const Tally& t, bool coupled) {
  std::string first;
  for (const auto& [term, count] : t.first)
    first += (first.empty() ? "" : "; ") + std::to_string(count) + "x " + term;
  std::printf("| %s | %d | %d | %s | %.3f | %.3f | %s |\n", name, t.sets, t.with_effect,
              coupled ? std::to_string(t.named).c_str() : "-", t.cv_before / t.sets,
              t.cv_after / t.sets, first.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const int null_sets = argc > 1 ? std::atoi(argv[1]) : 400;
  const int coupled_sets = argc > 2 ? std::atoi(argv[2]) : 40;
  std::printf(
      "| truth | sets | with an effect | coupling named | CV RMSE before | after | first "
      "accepted |\n|---|---|---|---|---|---|---|\n");
  const Tally none = run(Coupling::kNone, null_sets, 9000);
  print("eq. 3 (null)", none, false);
  print("speed slope by mu_s", run(Coupling::kMuS, coupled_sets, 7000), true);
  print("speed slope by mu_r", run(Coupling::kMuR, coupled_sets, 8000), true);
  std::printf("\nfalse-effect rate on null sets: %d of %d = %.2f %% (bound: alpha = 1 %%)\n",
              none.with_effect, none.sets, 100.0 * none.with_effect / none.sets);
  return 0;
}
