#include "engine/drum/spec.hpp"

namespace repose::engine {

std::vector<PsdPoint> table1_psd() {
  // Paper, Table 1 (laser diffraction, volume based), unscaled.
  return {
      {506.0e-6, 0.10}, {712.7e-6, 0.25}, {904.6e-6, 0.50}, {1123.0e-6, 0.75}, {1345.0e-6, 0.90}};
}

std::vector<PsdPoint> DrumSpec::psd_points() const {
  return psd.empty() ? table1_psd() : psd;
}

std::vector<std::string> preset_names() {
  return {"paper", "quick", "coarse", "tiny"};
}

std::string preset_purpose(std::string_view name) {
  if (name == "paper")
    return "The paper's set-up: the full-depth drum with end walls, a fixed run with statistics "
           "over its second half. The reference fidelity eq. 3 was fitted to; hours per point.";
  if (name == "quick")
    return "The paper's cross-section and particles in a periodic slice, rotated until the AoR "
           "is steady and its mean known to 0.2 deg: minutes per point on one core.";
  if (name == "coarse")
    return "The study preset: the paper's drum with particles 8x instead of 5x in a periodic "
           "slice, steady to 0.3 deg; about a tenth of quick's cost per point, its offset "
           "against paper and quick measured in docs/study.md.";
  if (name == "tiny")
    return "A few hundred particles in a small drum, for tests and demonstrations: seconds per "
           "point, not for fitting a plant's powder.";
  return "";
}

bool preset_spec(std::string_view name, DrumSpec* out) {
  DrumSpec s;  // defaults are the paper's drum
  s.psd = table1_psd();
  if (name == "paper") {
    s.mode = AorMode::kFixed;
  } else if (name == "quick") {
    // Same cross-section and particles; a periodic slice 6 d50 thick (d50 = 4.523 mm).
    s.periodic_axial = true;
    s.drum_length_m = 6.0 * 4.523e-3;
    s.mode = AorMode::kAuto;
    s.steady_window_s = 10.0;
    // Steady for 10 s and the mean known to 0.2 deg (its standard error from the series'
    // autocorrelation), so that slow drums, whose slumping series are noisier and slower, run
    // longer instead of ending with a less certain mean; at most 60 s of rotation.
    s.steady_sem_deg = 0.2;
    // And over at least 2 drum turns (24 s at 5 rpm): a shorter window of a slow drum misses the
    // bed's recirculation, and its own standard error is then 2-3x too small (docs/study.md).
    s.steady_window_turns = 2.0;
    s.max_duration_s = 60.0;
    // A cold start's window begins 5 s into the rotation, past its spin-up (measured on
    // coarse, the same drum: docs/study.md "The spin-up of a cold start").
    s.spin_up_s = 5.0;
  } else if (name == "coarse") {
    // The study preset: the paper's drum and PSD with particles x8 instead of x5 (d50 = 7.24 mm,
    // D / d50 = 19), in a periodic slice 4 d50 thick: about 1000 particles and a 1.6x longer time
    // step, so a point costs about a tenth of quick. Its offset against paper and quick is
    // measured in docs/study.md. Steady for 6 s and 2 drum turns, the mean known to 0.3 deg, at
    // most 40 s.
    s.psd_scale = 8.0;
    s.periodic_axial = true;
    s.drum_length_m = 4.0 * 8.0 * 0.9046e-3;
    s.mode = AorMode::kAuto;
    s.steady_window_s = 6.0;
    s.steady_sem_deg = 0.3;
    s.steady_window_turns = 2.0;
    s.max_duration_s = 40.0;
    // A cold start's window begins 5 s into the rotation: an earlier one read 0.3-0.5 deg high
    // at 20-30 rpm (docs/study.md "The spin-up of a cold start").
    s.spin_up_s = 5.0;
  } else if (name == "tiny") {
    // A few hundred particles: 8 cm drum, 2 cm periodic slice, particles x8 instead of x5.
    s.drum_diameter_m = 0.08;
    s.drum_length_m = 0.02;
    s.periodic_axial = true;
    s.psd_scale = 8.0;
    s.mode = AorMode::kAuto;
    s.steady_window_s = 2.0;
    s.max_duration_s = 5.0;
    s.settle_max_s = 1.0;
  } else {
    return false;
  }
  *out = s;
  return true;
}

}  // namespace repose::engine
