// How a DrumSpec becomes a DemSystem: the per-pair contact table, the walls, the Verlet skin.
// Shared by the run and the benchmark. Pure functions.
#pragma once

#include <vector>

#include "engine/dem_system.hpp"
#include "engine/drum_run.hpp"
#include "engine/drum_spec.hpp"
#include "engine/psd.hpp"

namespace repose::engine {

// Drum angular velocity [rad/s] from rpm.
double omega_of(const DrumSpec& spec);

// The spec's PSD table, or Table 1 when it has none.
std::vector<PsdPoint> psd_of(const DrumSpec& spec);

// Per-pair parameters for particle friction (mu_s, mu_r) (docs/contact-model.md §6, §10).
ContactTable contact_table(const DrumSpec& spec, double mu_s, double mu_r);

DrumWalls walls_of(const DrumSpec& spec, double omega);

// Verlet skin [m]: the smallest radius. Measured on the quick drum, 0.5 R_min rebuilt every ~20
// steps and ran ~20 % slower; 1 to 2 R_min are within noise of each other.
double skin_of(const SizeDistribution& psd);

// Neighbour-list rebuilds between spatial re-sorts of a drum's particles (DemSystem): a flowing
// bed mixes in a few drum turns, and a partner far away in memory costs a cache miss.
inline constexpr int kSortInterval = 10;

// A rotating system holding the particles of `bed`, forces initialised.
DemSystem rotating_system(const DrumSpec& spec, const SettledBed& bed, const SizeDistribution& psd,
                          double dt, int threads);

}  // namespace repose::engine
