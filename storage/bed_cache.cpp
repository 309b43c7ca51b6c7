#include "storage/bed_cache.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

namespace repose::storage {
namespace {

constexpr char kMagic[8] = {'R', 'P', 'S', 'B', 'E', 'D', '0', '2'};

template <typename T>
void put(std::ofstream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <typename T>
bool get(std::ifstream& in, T& v) {
  return static_cast<bool>(in.read(reinterpret_cast<char*>(&v), sizeof v));
}

}  // namespace

std::string BedCache::path_of(const std::string& key) const {
  return dir_ + "/" + key + ".bed";
}

std::optional<engine::SettledBed> BedCache::load(const std::string& fill_key) const {
  std::ifstream in(path_of(fill_key), std::ios::binary);
  if (!in) return std::nullopt;
  char magic[8];
  if (!in.read(magic, 8) || !std::equal(magic, magic + 8, kMagic)) return std::nullopt;
  engine::SettledBed bed;
  std::uint32_t key_len = 0;
  std::uint64_t n = 0;
  if (!get(in, key_len) || key_len > 256) return std::nullopt;
  bed.fill_key.resize(key_len);
  if (!in.read(bed.fill_key.data(), key_len) || bed.fill_key != fill_key) return std::nullopt;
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
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) return false;
  std::mt19937_64 salt(std::hash<std::thread::id>{}(std::this_thread::get_id()) ^
                       static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(&bed)));
  const std::string tmp = path_of(bed.fill_key) + ".tmp" + std::to_string(salt());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out.write(kMagic, 8);
    put(out, static_cast<std::uint32_t>(bed.fill_key.size()));
    out.write(bed.fill_key.data(), static_cast<std::streamsize>(bed.fill_key.size()));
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
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp, ec);
      return false;
    }
  }
  std::filesystem::rename(tmp, path_of(bed.fill_key), ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return false;
  }
  return true;
}

}  // namespace repose::storage
