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
  // (key, index) records sorted by key, then index: the stable order, from one contiguous sort.
  struct Keyed {
    double key;
    std::uint32_t i;
  };
  std::vector<Keyed> keyed(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double c[3] = {x[i].x, x[i].y, x[i].z};
    keyed[i] = {(index(c, 0) * order.radix[0] + index(c, 1)) * order.radix[1] + index(c, 2),
                static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
    return a.key < b.key || (a.key == b.key && a.i < b.i);
  });
  std::vector<std::uint32_t> old_of_new(n);
  for (std::size_t k = 0; k < n; ++k) old_of_new[k] = keyed[k].i;
  return old_of_new;
}

}  // namespace repose::engine
