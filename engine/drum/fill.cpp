#include "engine/drum/fill.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace repose::engine {

std::optional<SizeDistribution> spec_psd(const DrumSpec& spec, std::string* error) {
  SizeDistribution psd;
  const std::string why = SizeDistribution::build(spec.psd_points(), spec.psd_scale, &psd);
  if (why.empty()) return psd;
  if (error != nullptr) *error = "psd: " + why;
  return std::nullopt;
}

double target_solid_volume(const DrumSpec& spec) {
  const double r = 0.5 * spec.drum_diameter_m;
  return spec.fill_fraction * M_PI * r * r * spec.drum_length_m * spec.packing_fraction;
}

double particle_density(const DrumSpec& spec) {
  return spec.bulk_density_kg_m3 / spec.packing_fraction;
}

std::int64_t estimated_particles(const DrumSpec& spec) {
  const std::optional<SizeDistribution> psd = spec_psd(spec);
  if (!psd) return 0;
  return static_cast<std::int64_t>(std::llround(target_solid_volume(spec) / psd->mean_volume()));
}

std::vector<double> sample_radii(const SizeDistribution& psd, double solid_volume, Random& rng) {
  std::vector<double> radii;
  double v = 0.0;
  while (v < solid_volume) {
    const double r = psd.sample_radius(rng);
    const double dv = (4.0 / 3.0) * M_PI * r * r * r;
    if (v + dv > solid_volume && (v + dv - solid_volume) > (solid_volume - v)) break;
    radii.push_back(r);
    v += dv;
  }
  return radii;
}

std::string insert_particles(const std::vector<double>& radii, double drum_radius, double length,
                             bool periodic, Random& rng, std::vector<Vec3>* positions,
                             int max_tries) {
  const std::size_t n = radii.size();
  positions->assign(n, Vec3{});
  if (n == 0) return {};
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return radii[a] > radii[b]; });
  const double r_max = radii[order.front()];
  const double cell = 2.0 * r_max;
  const double half = 0.5 * length;
  // Hash grid of placed spheres.
  std::unordered_map<std::int64_t, std::vector<std::size_t>> grid;
  auto key = [](std::int64_t ix, std::int64_t iy, std::int64_t iz) {
    return (ix * 73856093) ^ (iy * 19349663) ^ (iz * 83492791);
  };
  const std::int64_t ny = std::max<std::int64_t>(1, static_cast<std::int64_t>(length / cell));
  auto iy_of = [&](double y) {
    std::int64_t iy = static_cast<std::int64_t>(std::floor((y + half) / cell));
    return periodic ? ((iy % ny) + ny) % ny : iy;
  };
  for (std::size_t idx : order) {
    const double r = radii[idx];
    const double y_lo = periodic ? -half : -half + r;
    const double y_hi = periodic ? half : half - r;
    if (r >= drum_radius || y_hi < y_lo) return "a particle does not fit in the drum";
    bool placed = false;
    for (int attempt = 0; attempt < max_tries && !placed; ++attempt) {
      const Vec3 x{rng.uniform(-drum_radius + r, drum_radius - r), rng.uniform(y_lo, y_hi),
                   rng.uniform(-drum_radius + r, drum_radius - r)};
      if (x.x * x.x + x.z * x.z > (drum_radius - r) * (drum_radius - r)) continue;
      const auto ix = static_cast<std::int64_t>(std::floor(x.x / cell));
      const auto iz = static_cast<std::int64_t>(std::floor(x.z / cell));
      const std::int64_t iy = iy_of(x.y);
      bool free = true;
      for (std::int64_t dz = -1; dz <= 1 && free; ++dz)
        for (std::int64_t dy = -1; dy <= 1 && free; ++dy)
          for (std::int64_t dx = -1; dx <= 1 && free; ++dx) {
            std::int64_t cy = iy + dy;
            if (periodic) cy = ((cy % ny) + ny) % ny;
            auto it = grid.find(key(ix + dx, cy, iz + dz));
            if (it == grid.end()) continue;
            for (std::size_t other : it->second) {
              Vec3 d = x - (*positions)[other];
              if (periodic) d.y -= length * std::nearbyint(d.y / length);
              const double cut = r + radii[other];
              if (norm2(d) < cut * cut) {
                free = false;
                break;
              }
            }
          }
      if (!free) continue;
      (*positions)[idx] = x;
      grid[key(ix, iy, iz)].push_back(idx);
      placed = true;
    }
    if (!placed) return "no free place for a particle: the fill is too dense for random insertion";
  }
  return {};
}

std::string fill_drum(const DrumSpec& spec, const SizeDistribution& psd, std::vector<double>* radii,
                      std::vector<Vec3>* positions) {
  Random rng(spec.seed);
  *radii = sample_radii(psd, target_solid_volume(spec), rng);
  if (static_cast<std::int64_t>(radii->size()) > spec.max_particles) {
    return "the fill needs " + std::to_string(radii->size()) +
           " particles, more than max_particles = " + std::to_string(spec.max_particles);
  }
  return insert_particles(*radii, 0.5 * spec.drum_diameter_m, spec.drum_length_m,
                          spec.periodic_axial, rng, positions);
}

}  // namespace repose::engine
