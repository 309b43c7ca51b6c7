// Spatial order of particles: ranked by the cell of a regular grid they lie in, cells taken in
// lexicographic order of their indices along three axes (major to minor), stable within a cell,
// so that neighbours end up near each other in memory. Used by DemSystem's periodic re-sort and
// for the order a settled bed is stored in. Lengths in m. Pure; thread-safe.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/vec3.hpp"

namespace repose::engine {

struct CellOrder {
  Vec3 lo;                        // corner of cell (0, 0, 0) [m]
  double cell = 1.0;              // cell width [m]
  std::array<int, 3> axis{};      // axes (0 x, 1 y, 2 z), major to minor
  std::array<double, 3> cells{};  // cells along each of axis[0..2]: an index is clamped to
                                  // [0, cells - 1]; +infinity: not clamped
  std::array<double, 2> radix{};  // the rank is (i0 radix[0] + i1) radix[1] + i2
};

// old_of_new: the index of the particle that goes to place k, for every k.
std::vector<std::uint32_t> cell_order(const std::vector<Vec3>& x, const CellOrder& order);

}  // namespace repose::engine
