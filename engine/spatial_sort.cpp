#include "engine/spatial_sort.hpp"

#include <algorithm>
#include <cmath>

namespace repose::engine {

std::vector<std::uint32_t> cell_order(const std::vector<Vec3>& x, const CellOrder& order) {
  const std::size_t n = x.size();
  const double lo[3] = {order.lo.x, order.lo.y, order.lo.z};
  auto index = [&](const double c[3], int k) {
    const int a = order.axis[k];
    const double i = std::floor((c[a] - lo[a]) / order.cell);
    return std::isinf(order.cells[k]) ? i : std::clamp(i, 0.0, order.cells[k] - 1.0);
  };
  std::vector<double> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double c[3] = {x[i].x, x[i].y, x[i].z};
    key[i] = (index(c, 0) * order.radix[0] + index(c, 1)) * order.radix[1] + index(c, 2);
  }
  std::vector<std::uint32_t> old_of_new(n);
  for (std::size_t i = 0; i < n; ++i) old_of_new[i] = static_cast<std::uint32_t>(i);
  std::stable_sort(old_of_new.begin(), old_of_new.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  return old_of_new;
}

}  // namespace repose::engine
