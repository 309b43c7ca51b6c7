// The order a warm-start sweep queues its points in, so that each job can branch from a
// neighbour that ran before it: a nearest-neighbour chain under engine::flow_distance. Pure;
// thread-safe.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "engine/drum/flow_state.hpp"

namespace repose::service {

// A permutation of the points' indices: the first point, then each time the nearest point not
// yet taken (ties: the lower index). Quadratic in the number of points.
std::vector<std::size_t> branch_order(std::span<const engine::FlowPoint> points);

}  // namespace repose::service
