#include "model/bridge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "model/diagnosis_fit.hpp"
#include "model/fill_error.hpp"
#include "model/reference_models.hpp"

namespace repose::model {
namespace {

using diagnosis_detail::FitSetup;

// The faithful runs with every error widened by the fill-to-fill component when the replicates
// among them disagree (fill_error.hpp), and the words saying which error was used.
MeasurementSet widened(const MeasurementSet& set, FillError* used) {
  MeasurementSet out = set;
  if (!set.sd_given) return out;
  *used = fill_error(set.rows);
  if (used->applied)
    for (Observation& o : out.rows) o.sd_deg = std::hypot(o.sd_deg, used->fill_sd_deg);
  return out;
}

// Adds the cheap fit's uncertainty to the bridged model's covariance. The correction's free
// parameters F were fitted with the held ones H at the cheap fit's values, so they move with
// them: dF/dH = -(J_F' W J_F)^-1 J_F' W J_H at the faithful runs. With C the cheap covariance of
// H and S that sensitivity, the joint covariance is [[C, C S'], [S C, C_F + S C S']].
void propagate_cheap_covariance(Model* m, const Model& cheap, std::span<const Observation> rows) {
  const Eigen::Index p = m->params.size();
  const Eigen::Index p_cheap = cheap.params.size();
  std::vector<Eigen::Index> free, held;
  for (Eigen::Index i = 0; i < p; ++i) {
    if (!m->fixed[static_cast<std::size_t>(i)])
      free.push_back(i);
    else if (i < p_cheap)
      held.push_back(i);
  }
  if (free.empty() || held.empty()) return;
  const Eigen::Index nf = static_cast<Eigen::Index>(free.size());
  const Eigen::Index nh = static_cast<Eigen::Index>(held.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(nf, nf), b = Eigen::MatrixXd::Zero(nf, nh);
  std::vector<double> grad(static_cast<std::size_t>(p));
  const std::span<const double> params(m->params.data(), static_cast<std::size_t>(p));
  for (const Observation& o : rows) {
    evaluate(m->form, params, o, grad);
    const double w = 1.0 / (o.sd_deg * o.sd_deg);
    for (Eigen::Index r = 0; r < nf; ++r) {
      const double gr = grad[static_cast<std::size_t>(free[r])];
      for (Eigen::Index c = 0; c < nf; ++c) a(r, c) += w * gr * grad[static_cast<std::size_t>(free[c])];
      for (Eigen::Index c = 0; c < nh; ++c) b(r, c) += w * gr * grad[static_cast<std::size_t>(held[c])];
    }
  }
  const Eigen::MatrixXd s = -a.completeOrthogonalDecomposition().solve(b);
  Eigen::MatrixXd c(nh, nh);
  for (Eigen::Index r = 0; r < nh; ++r)
    for (Eigen::Index k = 0; k < nh; ++k) c(r, k) = cheap.covariance(held[r], held[k]);
  const Eigen::MatrixXd sc = s * c;
  const Eigen::MatrixXd scs = sc * s.transpose();
  for (Eigen::Index r = 0; r < nh; ++r)
    for (Eigen::Index k = 0; k < nh; ++k) m->covariance(held[r], held[k]) = c(r, k);
  for (Eigen::Index r = 0; r < nf; ++r) {
    for (Eigen::Index k = 0; k < nh; ++k) {
      m->covariance(free[r], held[k]) = sc(r, k);
      m->covariance(held[k], free[r]) = sc(r, k);
    }
    for (Eigen::Index k = 0; k < nf; ++k) m->covariance(free[r], free[k]) += scs(r, k);
  }
}

// The cheap model plus an offset term `k_level` [deg], refit alone: the level as a shift.
Baseline shift_baseline(const Model& cheap) {
  Baseline b;
  b.name = cheap.name;
  b.model = cheap;
  Term t;
  t.coefficient = "k_level";
  t.kind = TermKind::kOffset;
  b.model.form.terms.push_back(t);
  b.model.form.name = cheap.form.name + "+shift";
  const Eigen::Index p = cheap.params.size();
  b.model.params.conservativeResize(p + 1);
  b.model.params[p] = 0.0;
  b.model.covariance = Eigen::MatrixXd::Zero(p + 1, p + 1);
  b.model.covariance.topLeftCorner(p, p) = cheap.covariance;
  b.model.fixed.resize(static_cast<std::size_t>(p + 1), true);
  b.model.at_bound.resize(static_cast<std::size_t>(p + 1), false);
  b.refit = true;
  b.free = {t.coefficient};
  return b;
}

std::string rests_on_text(const std::vector<Basis>& bases) {
  std::string out;
  for (const Basis& b : bases)
    out += (out.empty() ? "" : " and ") + std::to_string(b.runs) + " " + b.preset + " runs (" +
           b.role + ")";
  return out;
}

double held_out_rmse(const Model& m, const MeasurementSet& set, const std::vector<std::size_t>& rows) {
  double sum2 = 0.0;
  const std::span<const double> params(m.params.data(), static_cast<std::size_t>(m.params.size()));
  for (std::size_t i : rows) {
    const double r = set.rows[i].aor_deg - evaluate(m.form, params, set.rows[i]);
    sum2 += r * r;
  }
  return std::sqrt(sum2 / static_cast<double>(rows.size()));
}

}  // namespace

BridgeReport bridge(const Model& cheap, const MeasurementSet& faithful,
                    const std::string& faithful_preset, const DiagnosisOptions& options) {
  if (faithful.size() < kMinBridgeRuns)
    throw MeasurementError("too few runs: " + std::to_string(faithful.size()) + " " +
                           faithful_preset + " runs; a bridge needs at least " +
                           std::to_string(kMinBridgeRuns));
  FillError used;
  const MeasurementSet set = widened(faithful, &used);
  BridgeReport out;
  DiagnosisReport scale = diagnose(set, level_baseline(cheap), options);
  DiagnosisReport shift = diagnose(set, shift_baseline(cheap), options);
  out.scale_cv_rmse_deg = scale.before.cv_rmse_deg;
  out.shift_cv_rmse_deg = shift.before.cv_rmse_deg;
  const bool use_shift = shift.before.cv_rmse_deg < scale.before.cv_rmse_deg;
  out.level = use_shift ? "shift" : "scale";
  out.selection = std::move(use_shift ? shift : scale);

  Model& m = out.model;
  m = out.selection.after_model;
  propagate_cheap_covariance(&m, cheap, set.rows);
  m.domain = cheap.domain;
  m.stats.fill_sd_deg = used.applied ? used.fill_sd_deg : 0.0;
  m.stats.error_model = used.in_words;
  for (Basis b : cheap.rests_on) {
    b.role = "shape";
    m.rests_on.push_back(b);
  }
  m.rests_on.push_back({faithful_preset, faithful.size(), "correction"});
  m.name = "bridge:" + faithful_preset;
  std::vector<std::string> corrections = {use_shift ? "a level shift k_level" : "a level scale a"};
  for (const CandidateResult& e : out.selection.effects) corrections.push_back(e.candidate.term);
  std::string list;
  for (const std::string& c : corrections) list += (list.empty() ? "" : ", ") + c;
  m.provenance = "bridge: the shape of " + cheap.name + " with " + list + " refit on " +
                 std::to_string(faithful.size()) + " " + faithful_preset + " runs; rests on " +
                 rests_on_text(m.rests_on);

  // The alternative: eq. 3 refit to the faithful runs alone, on the same folds.
  FitSetup direct;
  direct.form = base_form();
  direct.free = diagnosis_detail::refit_free_parameters(set);
  direct.sd_known = set.sd_given;
  direct.stop = options.stop;
  const diagnosis_detail::Folds folds = diagnosis_detail::make_folds(set.rows, options);
  out.direct.cv_rmse_deg = std::numeric_limits<double>::infinity();
  if (set.size() >= direct.free.size() + 1) {
    const Model paper = *reference_model("paper");
    try {
      const Model fitted = diagnosis_detail::fit_setup(direct, set.rows, paper, paper.params);
      out.direct = diagnosis_detail::figures_of(fitted, direct, set.rows, set.sd_given, folds);
    } catch (const DiagnosisStopped&) {
      throw;
    } catch (const std::exception&) {
      // The runs cannot refit eq. 3: the bridge is the only model.
    }
  }
  out.preferred = out.selection.after.cv_rmse_deg < out.direct.cv_rmse_deg;
  return out;
}

std::vector<LearningPoint> bridge_learning_curve(const Model& cheap, const MeasurementSet& faithful,
                                                 std::span<const std::size_t> sizes, int repeats,
                                                 std::uint64_t seed) {
  std::vector<LearningPoint> out;
  const std::size_t n = faithful.size();
  for (std::size_t size : sizes) {
    if (size < kMinBridgeRuns || size >= n) continue;
    LearningPoint pt;
    pt.runs = size;
    for (int r = 0; r < repeats; ++r) {
      std::vector<std::size_t> order(n);
      std::iota(order.begin(), order.end(), std::size_t{0});
      std::mt19937_64 rng(seed + 1000003ULL * size + static_cast<std::uint64_t>(r));
      std::shuffle(order.begin(), order.end(), rng);
      std::vector<std::size_t> test(order.begin() + static_cast<std::ptrdiff_t>(size), order.end());
      std::vector<std::size_t> drop;  // 1-based, for without_rows
      for (std::size_t i : test) drop.push_back(i + 1);
      const MeasurementSet train = without_rows(faithful, drop);

      const BridgeReport b = bridge(cheap, train, "faithful");
      const double br = held_out_rmse(b.model, faithful, test);
      pt.terms_mean += static_cast<double>(b.selection.effects.size());
      double dr = std::numeric_limits<double>::infinity();
      try {
        dr = held_out_rmse(fit_with_fill_error(base_form(), train.rows), faithful, test);
      } catch (const std::exception&) {
      }
      pt.bridge_rmse_deg += br;
      pt.bridge_worst_deg = std::max(pt.bridge_worst_deg, br);
      pt.direct_rmse_deg += dr;
      pt.direct_worst_deg = std::max(pt.direct_worst_deg, dr);
      ++pt.repeats;
    }
    if (pt.repeats == 0) continue;
    pt.bridge_rmse_deg /= pt.repeats;
    pt.direct_rmse_deg /= pt.repeats;
    pt.terms_mean /= pt.repeats;
    out.push_back(pt);
  }
  return out;
}

}  // namespace repose::model
