// The closed-loop cases of docs/closed-loop.md on generated data of known truth (the generator
// of the diagnosis tests, tests/model/diagnosis_synthetic.hpp): for each case the baseline's
// cross-validated RMSE and chi2/dof, the one-effect rule (one step, no hinges, as before issue
// 17) and the full sequence, averaged over its sizes and seeds, with the effects each named; then
// the false-discovery rates of the full sequence: null sets with at least one effect, and sets
// with one true effect that gain a second. Usage: diagnosis_study [NULL_SETS] (default 1200).
// Prints Markdown.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "model/diagnosis.hpp"
#include "tests/model/diagnosis_synthetic.hpp"

namespace {

using namespace repose::model;
using testing::make_synthetic;
using testing::SyntheticEffect;
using testing::SyntheticSpec;

struct Case {
  const char* name;
  SyntheticEffect effect;
  double size;
  std::vector<std::size_t> sizes;
  std::vector<std::uint64_t> seeds;
  std::size_t outliers = 0;
};

struct Mean {
  double sum = 0.0;
  int n = 0;
  void add(const std::optional<double>& v) {
    if (v) {
      sum += *v;
      ++n;
    }
  }
  std::string text() const {
    if (n == 0) return "-";
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", sum / n);
    return b;
  }
};

struct Column {
  Mean cv, chi2;
  std::map<std::string, int> found;  // effects named, joined with " + "
};

void add(Column* c, const ErrorFigures& e, const DiagnosisReport& r) {
  c->cv.add(e.cv_rmse_deg);
  c->chi2.add(e.chi2_dof);
  std::string terms;
  for (const auto& x : r.effects) terms += (terms.empty() ? "" : " + ") + x.candidate.term;
  if (!r.excluded_rows.empty()) terms += " (" + std::to_string(r.excluded_rows.size()) + " out)";
  ++c->found[terms.empty() ? "none" : terms];
}

std::string found_text(const Column& c) {
  std::string out;
  for (const auto& [terms, count] : c.found)
    out += (out.empty() ? "" : "; ") + std::to_string(count) + "x " + terms;
  return out;
}

void run_case(const Case& k) {
  Column base, one, seq, clean;
  DiagnosisOptions one_rule;
  one_rule.max_effects = 1;
  one_rule.candidates.hinges = false;
  DiagnosisOptions excluding;
  excluding.exclude_outliers = true;
  for (std::size_t n : k.sizes) {
    for (std::uint64_t seed : k.seeds) {
      SyntheticSpec spec{.n = n, .seed = seed, .effect = k.effect, .size = k.size};
      spec.gross_outliers = k.outliers;
      const auto syn = make_synthetic(spec);
      const MeasurementSet set = measurements_from_columns(syn.columns);
      const DiagnosisReport r1 = diagnose(set, refit_baseline(), one_rule);
      const DiagnosisReport rs = diagnose(set, refit_baseline());
      add(&base, rs.before, rs);
      add(&one, r1.after, r1);
      add(&seq, rs.after, rs);
      if (k.outliers) {
        const DiagnosisReport rc = diagnose(set, refit_baseline(), excluding);
        add(&clean, rc.after, rc);
      }
    }
  }
  std::string sizes;
  for (std::size_t n : k.sizes) sizes += (sizes.empty() ? "" : ", ") + std::to_string(n);
  std::printf("| %s | %s x %zu seeds | %s / %s | %s / %s | %s / %s | %s |\n", k.name, sizes.c_str(),
              k.seeds.size(), base.cv.text().c_str(), base.chi2.text().c_str(),
              one.cv.text().c_str(), one.chi2.text().c_str(), seq.cv.text().c_str(),
              seq.chi2.text().c_str(), found_text(seq).c_str());
  if (k.outliers)
    std::printf("| %s, --exclude-outliers | | | | %s / %s | %s |\n", k.name,
                clean.cv.text().c_str(), clean.chi2.text().c_str(), found_text(clean).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const int null_sets = argc > 1 ? std::atoi(argv[1]) : 1200;
  std::printf(
      "| case | n x seeds | baseline CV RMSE / chi2/dof | one effect | sequence | sequence "
      "found |\n|---|---|---|---|---|---|\n");
  const std::vector<std::uint64_t> six = {1, 2, 3, 4, 5, 6};
  run_case({"4 % one covariate", SyntheticEffect::kCovariate, 0.04, {30, 90}, six});
  run_case({"4 % + 4 % two covariates", SyntheticEffect::kTwoCovariates, 0.04, {60, 120}, six});
  run_case({"8 % hinge", SyntheticEffect::kHinge, 0.08, {60, 150}, six});
  run_case({"3 of 50 gross outliers, no effect", SyntheticEffect::kNone, 0.0, {50}, six, 3});
  run_case({"no effect", SyntheticEffect::kNone, 0.0, {30, 90}, six});

  int false_sets = 0, extra = 0;
  const int sizes[4] = {8, 24, 45, 150};
  for (int s = 0; s < null_sets; ++s) {
    const auto syn = make_synthetic({.n = static_cast<std::size_t>(sizes[s % 4]),
                                     .seed = 5000u + static_cast<std::uint64_t>(s)});
    false_sets +=
        !diagnose(measurements_from_columns(syn.columns), refit_baseline()).effects.empty();
  }
  const int one_sets = null_sets / 4;
  for (int s = 0; s < one_sets; ++s) {
    const auto syn = make_synthetic({.n = static_cast<std::size_t>(sizes[1 + s % 3]),
                                     .seed = 90000u + static_cast<std::uint64_t>(s),
                                     .effect = SyntheticEffect::kCovariate});
    extra += diagnose(measurements_from_columns(syn.columns), refit_baseline()).effects.size() > 1;
  }
  std::printf(
      "\nnull sets (n = 8, 24, 45, 150 in turn, seeds 5000+): %d of %d with an effect "
      "(%.2f %%)\n",
      false_sets, null_sets, 100.0 * false_sets / null_sets);
  std::printf(
      "one-effect sets (4 %%, n = 24, 45, 150, seeds 90000+): %d of %d with a false "
      "second effect (%.2f %%)\n",
      extra, one_sets, 100.0 * extra / one_sets);
  return 0;
}
