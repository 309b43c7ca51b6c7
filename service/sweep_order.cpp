#include "service/sweep_order.hpp"

#include <limits>

namespace repose::service {

std::vector<std::size_t> branch_order(std::span<const engine::FlowPoint> points) {
  std::vector<std::size_t> order;
  if (points.empty()) return order;
  std::vector<bool> taken(points.size(), false);
  std::size_t at = 0;
  taken[0] = true;
  order.push_back(0);
  while (order.size() < points.size()) {
    std::size_t next = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (taken[i]) continue;
      const double d = engine::flow_distance(points[at], points[i]);
      if (d < best) {
        best = d;
        next = i;
      }
    }
    taken[next] = true;
    order.push_back(next);
    at = next;
  }
  return order;
}

}  // namespace repose::service
