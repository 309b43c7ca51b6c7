#include "server/snapshot_keeper.hpp"

#include <cmath>

namespace repose::server {

SnapshotKeeper::SnapshotKeeper(double drum_diameter_m, double interval_s)
    : interval_s_(interval_s) {
  latest_.drum_diameter_m = drum_diameter_m;
}

void SnapshotKeeper::offer(const engine::ParticleSnapshot& s) {
  const auto& x = *s.position_m;
  const auto& v = *s.velocity_m_s;
  const auto& r = *s.radius_m;
  const std::size_t n = r.size();
  latest_.t_s = s.time_s;
  latest_.x_m.resize(n);
  latest_.z_m.resize(n);
  latest_.radius_m.resize(n);
  latest_.speed_m_s.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    latest_.x_m[i] = static_cast<float>(x[i].x);
    latest_.z_m[i] = static_cast<float>(x[i].z);
    latest_.radius_m[i] = static_cast<float>(r[i]);
    latest_.speed_m_s[i] =
        static_cast<float>(std::sqrt(v[i].x * v[i].x + v[i].y * v[i].y + v[i].z * v[i].z));
  }
  have_ = true;
}

std::optional<storage::JobSnapshot> SnapshotKeeper::take_due() {
  if (!have_) return std::nullopt;
  if (taken_t_s_ && latest_.t_s - *taken_t_s_ < interval_s_ - 1e-9) return std::nullopt;
  taken_t_s_ = latest_.t_s;
  return latest_;
}

std::optional<storage::JobSnapshot> SnapshotKeeper::last() const {
  if (!have_) return std::nullopt;
  return latest_;
}

}  // namespace repose::server
