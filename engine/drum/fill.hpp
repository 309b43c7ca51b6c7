// Filling a drum: the spec's size distribution, the particle count and radii its fill inputs
// ask for, then non-overlapping random insertion over the whole cylinder (largest first).
// Deterministic for a given seed. Lengths in m, volumes in m^3. Pure functions; thread-safe.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/drum/spec.hpp"
#include "engine/psd.hpp"
#include "engine/random.hpp"
#include "engine/vec3.hpp"

namespace repose::engine {

// The spec's size distribution: its PSD table (Table 1 when it has none) scaled by psd_scale.
// Nothing when the table is malformed; then *error (if given) says why, as "psd: <reason>".
std::optional<SizeDistribution> spec_psd(const DrumSpec& spec, std::string* error = nullptr);

// Solid volume [m^3] the fill needs: fill_fraction x drum volume x packing fraction.
double target_solid_volume(const DrumSpec& spec);

// Particle density [kg/m^3]: bulk density / packing fraction.
double particle_density(const DrumSpec& spec);

// Expected particle count for spec (solid volume / mean particle volume); 0 if the PSD is invalid.
std::int64_t estimated_particles(const DrumSpec& spec);

// Draws radii until their volume reaches the target (the last one kept if that lands closer).
std::vector<double> sample_radii(const SizeDistribution& psd, double solid_volume, Random& rng);

// Places spheres of the given radii without overlap inside the cylinder (radius R, length L,
// or a periodic slice of length L), uniformly at random. Returns an error message when a sphere
// finds no free place in `max_tries` attempts.
std::string insert_particles(const std::vector<double>& radii, double drum_radius, double length,
                             bool periodic, Random& rng, std::vector<Vec3>* positions,
                             int max_tries = 20000);

// The spec's particles, at rest where insert_particles put them (seeded by spec.seed). Returns
// an error message when the fill needs more than max_particles or does not fit.
std::string fill_drum(const DrumSpec& spec, const SizeDistribution& psd, std::vector<double>* radii,
                      std::vector<Vec3>* positions);

}  // namespace repose::engine
