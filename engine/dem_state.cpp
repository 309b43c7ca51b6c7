#include "engine/dem_state.hpp"

#include <cmath>

namespace repose::engine {

std::string state_error(const DemState& s) {
  const std::size_t n = s.position_m.size();
  if (s.velocity_m_s.size() != n || s.angular_velocity_rad_s.size() != n || s.force_n.size() != n ||
      s.torque_n_m.size() != n || s.radius_m.size() != n || s.id.size() != n ||
      s.wall_springs.size() != n || s.wall_touch.size() != n)
    return "per-particle arrays of different lengths";
  for (double r : s.radius_m)
    if (!(r > 0.0) || !std::isfinite(r)) return "a radius is not positive and finite";
  for (std::size_t k = 0; k < s.pair_springs.size(); ++k) {
    const PairSpring& p = s.pair_springs[k];
    if (p.i >= p.j || p.j >= n) return "a pair spring names particles out of order or range";
    if (k > 0) {
      const PairSpring& q = s.pair_springs[k - 1];
      if (q.i > p.i || (q.i == p.i && q.j >= p.j)) return "pair springs not sorted by (i, j)";
    }
  }
  return {};
}

}  // namespace repose::engine
