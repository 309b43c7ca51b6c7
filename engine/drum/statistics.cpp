#include "engine/drum/statistics.hpp"

#include <algorithm>
#include <cmath>

namespace repose::engine {

double aor_from_centre_of_mass(Vec3 c, Vec3 g) {
  const Vec3 perp{c.x, 0.0, c.z};
  const Vec3 gp{g.x, 0.0, g.z};
  const double len = norm(perp) * norm(gp);
  if (len == 0.0) return 0.0;
  return std::acos(std::clamp(dot(perp, gp) / len, -1.0, 1.0));
}

void window_stats(const std::vector<double>& t, const std::vector<double>& y, double from,
                  double to, double* mean, double* std) {
  double s = 0.0, s2 = 0.0;
  int n = 0;
  const double eps = 1e-9;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from - eps || t[i] > to + eps) continue;
    s += y[i];
    ++n;
  }
  *mean = n > 0 ? s / n : 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from - eps || t[i] > to + eps) continue;
    s2 += (y[i] - *mean) * (y[i] - *mean);
  }
  *std = n > 1 ? std::sqrt(s2 / (n - 1)) : 0.0;
}

double mean_standard_error(const std::vector<double>& y, double* tau_samples) {
  const int n = static_cast<int>(y.size());
  if (tau_samples) *tau_samples = 1.0;
  if (n < 3) return 0.0;
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= n;
  auto autocovariance = [&](int lag) {
    double c = 0.0;
    for (int i = 0; i + lag < n; ++i) c += (y[i] - mean) * (y[i + lag] - mean);
    return c / n;  // the biased estimator: positive definite, smaller noise at long lags
  };
  const double c0 = autocovariance(0);
  if (c0 <= 0.0) return 0.0;
  double tau = 1.0;
  for (int lag = 1; lag < n / 2; ++lag) {
    tau += 2.0 * autocovariance(lag) / c0;
    if (lag >= 5.0 * tau) break;
  }
  tau = std::max(1.0, tau);
  if (tau_samples) *tau_samples = tau;
  const double sample_var = c0 * n / (n - 1);
  return std::sqrt(sample_var * tau / n);
}

namespace {

// Marks s steady over samples [first, end) of the series and fills in that stretch's statistics.
void set_stretch(const std::vector<double>& t, const std::vector<double>& y, std::size_t first,
                 SteadyState* s) {
  s->steady = true;
  s->from_s = t[first];
  s->to_s = t.back();
  window_stats(t, y, s->from_s, s->to_s, &s->mean, &s->std);
  s->sem = mean_standard_error(std::vector<double>(y.begin() + first, y.end()), &s->tau_samples);
}

}  // namespace

SteadyState find_steady(const std::vector<double>& t, const std::vector<double>& y, int window,
                        double band_sigmas) {
  SteadyState out;
  const int n = static_cast<int>(y.size());
  if (window < 2 || n < 2 * window) return out;
  std::vector<double> mean(n, 0.0);
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    s += y[i];
    if (i >= window) s -= y[i - window];
    if (i >= window - 1) mean[i] = s / window;
  }
  const double m_last = mean[n - 1];
  double v = 0.0;
  for (int i = n - window; i < n; ++i) v += (y[i] - m_last) * (y[i] - m_last);
  const double band = band_sigmas * std::sqrt(v / (window - 1));
  int onset = n - 1;
  while (onset - 1 >= window - 1 && std::fabs(mean[onset - 1] - m_last) <= band) --onset;
  set_stretch(t, y, static_cast<std::size_t>(onset), &out);
  return out;
}

namespace {

double mean_of(const std::vector<double>& y, std::size_t from, std::size_t to) {
  double s = 0.0;
  for (std::size_t i = from; i < to; ++i) s += y[i];
  return s / static_cast<double>(to - from);
}

double sem_of(const std::vector<double>& y, std::size_t from, std::size_t to) {
  return mean_standard_error(std::vector<double>(y.begin() + from, y.begin() + to));
}

}  // namespace

SteadyState shed_spin_up(const std::vector<double>& t, const std::vector<double>& y,
                         const SteadyState& steady, double earliest_s) {
  if (!steady.steady || steady.from_s >= earliest_s - 1e-9) return steady;
  std::size_t first = 0;
  while (first < t.size() && t[first] < earliest_s - 1e-9) ++first;
  if (t.size() - first < 2) return SteadyState{};
  SteadyState out = steady;
  set_stretch(t, y, first, &out);
  return out;
}

HalvesTest compare_halves(const std::vector<double>& y, std::size_t from, std::size_t to) {
  HalvesTest h;
  if (to - from < 4) return h;
  const std::size_t mid = from + (to - from) / 2;
  h.drift = mean_of(y, mid, to) - mean_of(y, from, mid);
  // Both halves' errors from the later half's series: a transient in the first half would
  // inflate that half's autocorrelation time, and with it the threshold meant to catch it.
  const double sem_late = sem_of(y, mid, to);
  h.drift_sd = sem_late * std::sqrt(1.0 + static_cast<double>(to - mid) / (mid - from));
  h.agree = std::fabs(h.drift) <= kDriftSigmas * h.drift_sd;
  return h;
}

SteadyState trim_drift(const std::vector<double>& t, const std::vector<double>& y,
                       const SteadyState& steady, int min_half) {
  if (!steady.steady || t.empty()) return steady;
  const std::size_t n = t.size();
  std::size_t i0 = 0;
  while (i0 < n && t[i0] < steady.from_s - 1e-9) ++i0;
  const std::size_t min_len = 2 * static_cast<std::size_t>(std::max(2, min_half));
  SteadyState out = steady;
  while (n - i0 >= min_len) {
    const HalvesTest h = compare_halves(y, i0, n);
    out.drift = h.drift;
    out.drift_sd = h.drift_sd;
    if (h.agree) break;
    i0 += (n - i0) / 2;
  }
  if (t[i0] > steady.from_s + 1e-9) set_stretch(t, y, i0, &out);
  return out;
}

bool steady_window_complete(const DrumSpec& spec, const SteadyState& steady) {
  return spec.mode == AorMode::kAuto && steady.steady &&
         steady.to_s - steady.from_s >= spec.steady_window_needed_s() - 1e-9;
}

bool steady_target_met(const DrumSpec& spec, const SteadyState& steady) {
  return steady_window_complete(spec, steady) &&
         (spec.steady_sem_deg <= 0.0 || steady.sem <= spec.steady_sem_deg);
}

AorStats aor_statistics(const DrumSpec& spec, const std::vector<double>& t_s,
                        const std::vector<double>& aor_deg, const SteadyState& steady) {
  AorStats a;
  if (spec.mode == AorMode::kFixed) {
    a.from_s = spec.stats_from_s;
    a.to_s = spec.duration_s;
    window_stats(t_s, aor_deg, a.from_s, a.to_s, &a.mean_deg, &a.std_deg);
    a.steady = steady.steady && steady.from_s <= spec.stats_from_s + 1e-9;
  } else if (steady_window_complete(spec, steady)) {
    a.mean_deg = steady.mean;
    a.std_deg = steady.std;
    a.from_s = steady.from_s;
    a.to_s = steady.to_s;
    a.steady = true;
  } else {
    // Never steady for a whole window: report the last window, flagged as not steady.
    a.to_s = t_s.empty() ? 0.0 : t_s.back();
    a.from_s = std::max(0.0, a.to_s - spec.steady_window_needed_s());
    window_stats(t_s, aor_deg, a.from_s, a.to_s, &a.mean_deg, &a.std_deg);
    a.steady = false;
  }
  std::vector<double> window;
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (t_s[i] >= a.from_s - 1e-9 && t_s[i] <= a.to_s + 1e-9) window.push_back(aor_deg[i]);
  }
  // Fixed mode is also steady by the window's own halves: the band's reference is one moving
  // window, whose mean and std alone can fail a steady series (a smooth full-depth drum, a
  // slumping slow one).
  if (spec.mode == AorMode::kFixed && !a.steady)
    a.steady = compare_halves(window, 0, window.size()).agree;
  double tau_samples = 1.0;
  a.sem_deg = mean_standard_error(window, &tau_samples);
  a.tau_s = tau_samples * spec.sample_interval_s;
  return a;
}

}  // namespace repose::engine
