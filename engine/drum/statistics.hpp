// Statistics of a drum run's angle of repose (paper §3; docs/contact-model.md §9).
// aor_from_centre_of_mass: the angle between gravity and the line from the drum axis to the
// bed's centre of mass, in the plane normal to the axis (y); unsigned, so it does not depend on
// the direction of rotation. find_steady: the paper's moving-window rule. aor_statistics: the
// window a run reports. Angles in rad or deg as named, times in s. Pure functions; thread-safe.
#pragma once

#include <vector>

#include "engine/drum/spec.hpp"
#include "engine/vec3.hpp"

namespace repose::engine {

// AoR [rad] for a centre of mass c (relative to a point on the axis) and gravity g (any length,
// normal to y). Returns 0 when c lies on the axis.
double aor_from_centre_of_mass(Vec3 c, Vec3 g);

struct SteadyState {
  bool steady = false;  // a steady stretch ends at the last sample
  double from_s = 0.0;  // its onset (time of the first in-band moving window's last sample)
  double to_s = 0.0;    // the last sample's time
  double mean = 0.0;    // mean and sample standard deviation of the series over [from, to]
  double std = 0.0;
  double sem = 0.0;          // standard error of that mean (mean_standard_error)
  double tau_samples = 1.0;  // the stretch's integrated autocorrelation time [samples]
  // trim_drift's last test: the second half's mean minus the first half's, and that
  // difference's standard error (0 when it made no test).
  double drift = 0.0;
  double drift_sd = 0.0;
};

// Moving mean and standard deviation over windows of `window` samples (the paper: 1 s). The
// series is steady from the earliest window after which every moving mean stays within
// [m - k s, m + k s], m and s being the mean and std of the last window. The paper's reading is
// k = 1; the engine uses k = 2 (kSteadyBandSigmas) because m is itself a 1 s average whose own
// noise would otherwise reset the onset at random. Needs at least two windows.
inline constexpr double kSteadyBandSigmas = 2.0;
SteadyState find_steady(const std::vector<double>& t, const std::vector<double>& y, int window,
                        double band_sigmas = kSteadyBandSigmas);

// A cold start's steady stretch begun no earlier than earliest_s (DrumSpec::spin_up_s): the part
// from the first sample at or after earliest_s, with its own statistics, or not steady while
// fewer than two samples lie there. A stretch that begins later, or is not steady, is returned as
// it is.
SteadyState shed_spin_up(const std::vector<double>& t, const std::vector<double>& y,
                         const SteadyState& steady, double earliest_s);

// The halves test of samples [from, to) of y: the second half's mean minus the first's, that
// difference's standard error (both halves' errors from the second half's series, see
// trim_drift), and whether they agree within kDriftSigmas of it. Fewer than 4 samples: no test
// (agree false, drift and drift_sd 0).
struct HalvesTest {
  double drift = 0.0;
  double drift_sd = 0.0;
  bool agree = false;
};
HalvesTest compare_halves(const std::vector<double>& y, std::size_t from, std::size_t to);

// A steady stretch can still hold a slow transient, such as the decay of a cold start's spin-up,
// that the moving-window band is too wide to see. trim_drift compares the stretch's two halves:
// while their means differ by more than kDriftSigmas standard errors of the difference, it drops
// the first half, as long as each half keeps at least min_half samples. Both halves' errors are
// taken from the later half's series (its std and autocorrelation time, mean_standard_error),
// since a transient in the first half would inflate that half's own estimate. Returns the
// stretch that is left, its statistics and the last test made. A stretch that is not steady is
// returned as it is.
inline constexpr double kDriftSigmas = 3.0;
SteadyState trim_drift(const std::vector<double>& t, const std::vector<double>& y,
                       const SteadyState& steady, int min_half);

// Mean and sample standard deviation of y over samples with from <= t <= to.
void window_stats(const std::vector<double>& t, const std::vector<double>& y, double from,
                  double to, double* mean, double* std);

// The standard error of the mean of y, a stationary but autocorrelated series: s sqrt(tau / n),
// with tau the integrated autocorrelation time in samples, 1 + 2 sum_k rho(k), summed up to the
// first lag M >= 5 tau(M) (Sokal's automatic window). tau is clamped to at least 1 (an
// anti-correlated series is not credited with more than n independent samples); *tau_samples
// receives it when given. 0 for fewer than 3 samples or a constant series.
double mean_standard_error(const std::vector<double>& y, double* tau_samples = nullptr);

// The AoR a run reports, over its statistics window [deg].
struct AorStats {
  double mean_deg = 0.0;
  double std_deg = 0.0;
  double sem_deg = 0.0;  // standard error of mean_deg (mean_standard_error over the window)
  double tau_s = 0.0;    // the window's integrated autocorrelation time [s]
  double from_s = 0.0;   // statistics window used
  double to_s = 0.0;
  bool steady = false;  // the steady-state rule held over the window
};

// True when the series has been steady for spec.steady_window_needed_s() (auto mode).
bool steady_window_complete(const DrumSpec& spec, const SteadyState& steady);
// True when an auto-mode run may stop: the steady window is complete and, when the spec sets
// steady_sem_deg, its mean's standard error is within it (so that a run's mean is equally
// certain at every speed; max_duration_s still bounds the run).
bool steady_target_met(const DrumSpec& spec, const SteadyState& steady);

// The statistics of a finished rotation's series (t_s, aor_deg), whose steady state at the end
// was `steady`: fixed mode over [stats_from_s, duration_s], steady when the band rule's onset is
// at or before stats_from_s or the window's halves agree (compare_halves); auto mode over the
// steady window when it was complete, else over the last steady_window_needed_s(), flagged as
// not steady.
AorStats aor_statistics(const DrumSpec& spec, const std::vector<double>& t_s,
                        const std::vector<double>& aor_deg, const SteadyState& steady);

}  // namespace repose::engine
