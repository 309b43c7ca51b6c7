// Filling a drum: particle count and radii from the fill inputs, then non-overlapping random
// insertion over the whole cylinder (largest first). Deterministic for a given seed. Pure.
#pragma once

#include <string>
#include <vector>

#include "engine/drum_spec.hpp"
#include "engine/psd.hpp"
#include "engine/vec3.hpp"

namespace repose::engine {

// Solid volume [m^3] the fill needs: fill_fraction x drum volume x packing fraction.
double target_solid_volume(const DrumSpec& spec);

// Particle density [kg/m^3]: bulk density / packing fraction.
double particle_density(const DrumSpec& spec);

// Draws radii until their volume reaches the target (the last one kept if that lands closer).
std::vector<double> sample_radii(const SizeDistribution& psd, double solid_volume, Random& rng);

// Places spheres of the given radii without overlap inside the cylinder (radius R, length L,
// or a periodic slice of length L), uniformly at random. Returns an error message when a sphere
// finds no free place in `max_tries` attempts.
std::string insert_particles(const std::vector<double>& radii, double drum_radius, double length,
                             bool periodic, Random& rng, std::vector<Vec3>* positions,
                             int max_tries = 20000);

}  // namespace repose::engine
