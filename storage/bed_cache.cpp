#include "storage/bed_cache.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>

#include "storage/binary_file.hpp"

namespace repose::storage {
namespace {

constexpr char kBedMagic[8] = {'R', 'P', 'S', 'B', 'E', 'D', '0', '2'};

}  // namespace

std::string BedCache::path_of(const std::string& key) const {
  return dir_ + "/" + key + ".bed";
}

std::optional<engine::SettledBed> BedCache::load(const std::string& fill_key) const {
  using binary::get;
  std::ifstream in(path_of(fill_key), std::ios::binary);
  if (!in) return std::nullopt;
  char magic[8];
  if (!in.read(magic, 8) || !std::equal(magic, magic + 8, kBedMagic)) return std::nullopt;
  engine::SettledBed bed;
  std::uint64_t n = 0;
  if (!binary::get_string(in, bed.fill_key, 256) || bed.fill_key != fill_key) return std::nullopt;
  if (!get(in, bed.particle_density_kg_m3) || !get(in, bed.settle_time_s) ||
      !get(in, bed.settle_steps) || !get(in, bed.final_energy_ratio) || !get(in, bed.settled) ||
      !get(in, n) || n > 10000000)
    return std::nullopt;
  bed.position_m.resize(n);
  bed.radius_m.resize(n);
  for (auto& x : bed.position_m)
    if (!get(in, x.x) || !get(in, x.y) || !get(in, x.z)) return std::nullopt;
  for (auto& r : bed.radius_m)
    if (!get(in, r)) return std::nullopt;
  return bed;
}

bool BedCache::store(const engine::SettledBed& bed) const {
  using binary::put;
  return binary::write_atomically(path_of(bed.fill_key), [&](std::ostream& out) {
    out.write(kBedMagic, 8);
    binary::put_string(out, bed.fill_key);
    put(out, bed.particle_density_kg_m3);
    put(out, bed.settle_time_s);
    put(out, bed.settle_steps);
    put(out, bed.final_energy_ratio);
    put(out, bed.settled);
    put(out, static_cast<std::uint64_t>(bed.position_m.size()));
    for (const auto& x : bed.position_m) {
      put(out, x.x);
      put(out, x.y);
      put(out, x.z);
    }
    for (double r : bed.radius_m) put(out, r);
  });
}

}  // namespace repose::storage
