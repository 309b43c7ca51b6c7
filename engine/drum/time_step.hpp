// The time-step rule of a drum run, and what a run may cost. Seconds. Pure functions;
// thread-safe.
#pragma once

#include "engine/drum/spec.hpp"
#include "engine/psd.hpp"

namespace repose::engine {

// The time step the run will use [s]: dt_s if given, else dt_rayleigh_fraction x the Rayleigh
// time of the PSD's smallest radius, shortened so that sample_interval_s is a whole number of
// steps. 0 if the PSD is invalid.
double run_time_step(const DrumSpec& spec);
// The same for the spec's size distribution psd (spec_psd), already built.
double run_time_step(const DrumSpec& spec, const SizeDistribution& psd);

// Upper bound on the particle-steps a run of spec costs: estimated_particles x the steps of the
// longest settle (settle_max_s) and rotation (duration_s, or max_duration_s in auto mode) it may
// take. 0 if the PSD is invalid. Multiply by ~1e-7 s for the wall time on one core.
double max_particle_steps(const DrumSpec& spec);

}  // namespace repose::engine
