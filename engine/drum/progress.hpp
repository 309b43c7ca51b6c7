// Progress of a drum run's phase: one reporter for settling and rotation, which calls
// RunControl::on_progress at most every progress_interval_wall_s and estimates the wall time
// left from the phase's own rate so far. Wall time from std::chrono::steady_clock, in s. One
// reporter per phase, used on the run's thread.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>

#include "engine/drum/control.hpp"
#include "engine/drum/spec.hpp"
#include "engine/drum/statistics.hpp"

namespace repose::engine {

// Wall seconds since t0.
double seconds_since(std::chrono::steady_clock::time_point t0);

// When the rotation is expected to end [s of rotation]: duration_s in fixed mode; in auto mode
// the end of the steady window, counted from the current steady stretch's onset when the series
// is steady, else from now (the soonest it can end), and never from before earliest_s (the
// run's steady_window_earliest_s); with a steady_sem_deg target the stretch long enough to meet
// it at the current standard error; never past max_duration_s.
double expected_rotation_end(const DrumSpec& spec, const SteadyState& steady, double now_s,
                             double earliest_s);

class ProgressReporter {
 public:
  // Starts the phase's wall clock. `phase` must outlive the reporter.
  ProgressReporter(const RunControl& control, const char* phase, std::size_t particles);

  // Wall seconds since the phase started.
  double wall_s() const { return seconds_since(t0_); }
  // True when a report is wanted now: a callback is set and the interval has passed since the
  // last report; the next interval starts now.
  bool due();
  // Sends p with its phase, the simulated time, the rate and an ETA filled in: the wall seconds
  // that sim_left_s more simulated seconds take at this phase's rate so far.
  void send(RunProgress p, double sim_time_s, double sim_left_s, std::int64_t steps) const;

 private:
  const RunControl& control_;
  const char* phase_;
  double particles_;
  std::chrono::steady_clock::time_point t0_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace repose::engine
