#include "storage/flow_file.hpp"

#include <algorithm>
#include <fstream>

#include "storage/binary_file.hpp"

namespace repose::storage {
namespace {

constexpr char kFlowMagic[8] = {'R', 'P', 'S', 'F', 'L', 'O', 'W', '1'};
constexpr std::uint64_t kMaxParticles = 10'000'000;
constexpr std::uint64_t kMaxPairs = 20 * kMaxParticles;

// Opens path and reads the magic and the header into *f; false with *error set on failure.
bool read_header(std::ifstream& in, const std::string& path, engine::FlowState* f,
                 std::string* error) {
  if (!in) {
    *error = "cannot open " + path;
    return false;
  }
  char magic[8];
  if (!in.read(magic, 8) || !std::equal(magic, magic + 8, kFlowMagic)) {
    *error = path + " is not a Repose flow-state file";
    return false;
  }
  using binary::get;
  if (!(binary::get_string(in, f->fill_key, 256) && get(in, f->particle_density_kg_m3) &&
        get(in, f->mu_s) && get(in, f->mu_r) && get(in, f->rpm) && get(in, f->rotation_time_s))) {
    *error = path + " is truncated or damaged";
    return false;
  }
  return true;
}

}  // namespace

bool write_flow_state(const std::string& path, const engine::FlowState& flow) {
  using binary::put;
  using binary::put_array;
  return binary::write_atomically(path, [&](std::ostream& out) {
    out.write(kFlowMagic, 8);
    binary::put_string(out, flow.fill_key);
    put(out, flow.particle_density_kg_m3);
    put(out, flow.mu_s);
    put(out, flow.mu_r);
    put(out, flow.rpm);
    put(out, flow.rotation_time_s);
    const engine::DemState& s = flow.dem;
    put_array(out, s.position_m);
    put_array(out, s.velocity_m_s);
    put_array(out, s.angular_velocity_rad_s);
    put_array(out, s.force_n);
    put_array(out, s.torque_n_m);
    put_array(out, s.radius_m);
    put_array(out, s.id);
    put_array(out, s.pair_springs);
    put_array(out, s.wall_springs);
    put_array(out, s.wall_touch);
  });
}

std::optional<engine::FlowState> read_flow_header(const std::string& path, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  engine::FlowState f;
  if (!read_header(in, path, &f, error)) return std::nullopt;
  return f;
}

std::optional<engine::FlowState> read_flow_state(const std::string& path, std::string* error) {
  using binary::get_array;
  std::ifstream in(path, std::ios::binary);
  engine::FlowState f;
  if (!read_header(in, path, &f, error)) return std::nullopt;
  engine::DemState& s = f.dem;
  const bool ok =
      get_array(in, s.position_m, kMaxParticles) && get_array(in, s.velocity_m_s, kMaxParticles) &&
      get_array(in, s.angular_velocity_rad_s, kMaxParticles) &&
      get_array(in, s.force_n, kMaxParticles) && get_array(in, s.torque_n_m, kMaxParticles) &&
      get_array(in, s.radius_m, kMaxParticles) && get_array(in, s.id, kMaxParticles) &&
      get_array(in, s.pair_springs, kMaxPairs) && get_array(in, s.wall_springs, kMaxParticles) &&
      get_array(in, s.wall_touch, kMaxParticles);
  if (!ok) {
    *error = path + " is truncated or damaged";
    return std::nullopt;
  }
  if (const std::string fault = engine::state_error(s); !fault.empty()) {
    *error = path + ": " + fault;
    return std::nullopt;
  }
  if (!(f.particle_density_kg_m3 > 0.0)) {
    *error = path + ": particle density is not positive";
    return std::nullopt;
  }
  return f;
}

}  // namespace repose::storage
