// How a DrumSpec becomes a DemSystem: the contact table of each phase, the walls, the Verlet skin
// and the system holding a set of particles. Shared by settling, rotation and the benchmark. SI
// units. Pure functions; thread-safe.
#pragma once

#include <vector>

#include "engine/contact/params.hpp"
#include "engine/dem_system.hpp"
#include "engine/drum/flow_state.hpp"
#include "engine/drum/settled_bed.hpp"
#include "engine/drum/spec.hpp"
#include "engine/psd.hpp"

namespace repose::engine {

// Drum angular velocity [rad/s] from rpm.
double omega_of(const DrumSpec& spec);

// The rotation's parameters per kind of contact, for particle friction (mu_s, mu_r): the spec's
// moduli under its convention and its damping (docs/contact-model.md §6, §10).
ContactTable contact_table(const DrumSpec& spec, double mu_s, double mu_r);

// The settling parameters: the settle frictions, and tangential springs damped like the normal
// ones (gamma_t = max(gamma_t, gamma_n)) so that elastic oscillations die out.
ContactTable settling_contact_table(const DrumSpec& spec);

DrumWalls walls_of(const DrumSpec& spec, double omega);

// Verlet skin [m]: 1.1 x the smallest radius. Measured on the quick drum, 0.5 R_min rebuilt
// every ~20 steps and ran ~20 % slower; on the flowing paper drum (after 0.5 s of rotation,
// a rebuild every ~35 steps) 1.1 R_min ran 2-3 % faster than 1.3 on one and two threads, and
// than 1.0 (with pair-pass blocks of 4096; with blocks of 1024, 1.3 had been the fastest).
double skin_of(const SizeDistribution& psd);

// Neighbour-list rebuilds between spatial re-sorts of a drum's particles (DemSystem): a flowing
// bed mixes in a few drum turns, and a partner far away in memory costs a cache miss. On the
// flowing paper drum (a rebuild every ~27 steps) the force passes ran as fast sorted every 2, 10
// or 30 rebuilds, while each sort (5 ms, one thread) cost two threads 3-4 % at 10.
inline constexpr int kSortInterval = 30;

// A drum turning at omega [rad/s] with contact parameters `table`, holding spheres at rest at
// positions x with radii r [m] and density [kg/m^3], forces initialised.
DemSystem drum_system(const DrumSpec& spec, double omega, const ContactTable& table,
                      const std::vector<Vec3>& x, const std::vector<double>& r, double density,
                      const SizeDistribution& psd, double dt, int threads);

// The rotating drum of spec holding the particles of `bed`.
DemSystem rotating_system(const DrumSpec& spec, const SettledBed& bed, const SizeDistribution& psd,
                          double dt, int threads);

// The rotating drum of spec carrying on from `flow` (state_error(flow.dem) empty): its particles
// moving and its springs loaded as they were.
DemSystem rotating_system(const DrumSpec& spec, const FlowState& flow, const SizeDistribution& psd,
                          double dt, int threads);

}  // namespace repose::engine
