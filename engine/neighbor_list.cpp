#include "engine/neighbor_list.hpp"

#include <algorithm>
#include <cmath>

#include "engine/contact/geometry.hpp"
#include "engine/ordered_places.hpp"

namespace repose::engine {
namespace {

struct Grid {
  int nx, ny, nz;
  double sx, sy, sz;  // cell size per axis
  double ix, iy, iz;  // their inverses
  Vec3 lo;
  bool periodic_y;

  // The cell of coordinate v along an axis starting at `from` with n cells of 1 / inv (clamped to
  // the edge cells): monotone in v, so the cells of [v - a, v + a] are those from
  // index(v - a) to index(v + a).
  static int index(double v, double from, double inv, int n) {
    const int c = static_cast<int>(std::floor((v - from) * inv));
    return c < 0 ? 0 : (c >= n ? n - 1 : c);
  }
  std::uint32_t cell(Vec3 p) const {
    const int cx = index(p.x, lo.x, ix, nx);
    const int cy = index(p.y, lo.y, iy, ny);
    const int cz = index(p.z, lo.z, iz, nz);
    return static_cast<std::uint32_t>((cz * ny + cy) * nx + cx);
  }
};

// Cells at least `cell_x` wide along x and `cell` along y and z; widened when the box is so sparse
// that the grid would hold more than a few cells per particle (wider cells stay correct, they
// only add candidates).
Grid make_grid(const CellGridBox& box, double cell_x, double cell, std::size_t particles) {
  Grid g{};
  g.lo = box.lo;
  g.periodic_y = box.periodic_y;
  const double max_cells = 4.0 * static_cast<double>(particles) + 64.0;
  auto count = [&cell](double extent) { return std::max(1, static_cast<int>(extent / cell)); };
  for (;;) {
    g.nx = std::max(1, static_cast<int>((box.hi.x - box.lo.x) / cell_x));
    g.ny = count(box.hi.y - box.lo.y);
    g.nz = count(box.hi.z - box.lo.z);
    if (static_cast<double>(g.nx) * g.ny * g.nz <= max_cells) break;
    cell *= 1.25;
    cell_x *= 1.25;
  }
  g.sx = (box.hi.x - box.lo.x) / g.nx;
  g.sy = (box.hi.y - box.lo.y) / g.ny;
  g.sz = (box.hi.z - box.lo.z) / g.nz;
  g.ix = 1.0 / g.sx, g.iy = 1.0 / g.sy, g.iz = 1.0 / g.sz;
  return g;
}

}  // namespace

void NeighborList::build(const std::vector<Vec3>& x, const std::vector<double>& r,
                         const CellGridBox& box, double skin, int threads, std::size_t block) {
  const std::size_t n = x.size();
  double r_max = 0.0;
  for (double ri : r) r_max = std::max(r_max, ri);
  // Cells as wide as the largest pair's reach across the rows (y, z), a quarter of it along them
  // (x), where a row's cells are one run of memory: finer cells along x cost no more rows.
  const double reach_max = 2.0 * r_max + skin;
  const Grid grid = make_grid(box, reach_max / 4.0, reach_max, n);
  const double period = box.hi.y - box.lo.y;
  const std::size_t ncell = static_cast<std::size_t>(grid.nx) * grid.ny * grid.nz;

  // Counting sort of particles into cells, within a cell in index order: each thread counts the
  // cells of a contiguous range of particles, and places them after those of the threads before
  // it once the counts are summed.
  const int parts = threads < 1 ? 1 : threads;
  cell_of_.resize(n);
  cell_start_.resize(ncell + 1);
  cell_items_.resize(n);
  cell_x_.resize(n), cell_y_.resize(n), cell_z_.resize(n), cell_r_.resize(n);
  part_cells_.resize(static_cast<std::size_t>(parts));
#pragma omp parallel num_threads(parts)
  {
    const ThreadRange own = thread_range(n);
    std::vector<std::uint32_t>& next = part_cells_[own.thread];  // counts, then places, per cell
    next.assign(ncell, 0);
    for (std::size_t i = own.begin; i < own.end; ++i) {
      cell_of_[i] = grid.cell(x[i]);
      ++next[cell_of_[i]];
    }
#pragma omp barrier
#pragma omp single
    places_from_counts(part_cells_, own.threads, ncell, cell_start_.data());
    for (std::size_t i = own.begin; i < own.end; ++i)
      cell_items_[next[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
#pragma omp barrier
    // The cells' particles laid out in cell order (positions and radii side by side), so that
    // the candidates of a row of cells are one contiguous run of memory.
#pragma omp for schedule(static)
    for (std::size_t q = 0; q < n; ++q) {
      const std::uint32_t j = cell_items_[q];
      cell_x_[q] = x[j].x, cell_y_[q] = x[j].y, cell_z_[q] = x[j].z, cell_r_[q] = r[j];
    }
  }

  // Each pair is found once, from its larger member (of equal radii, the lower index): a
  // partner j no larger than i is within r_i + r_j + skin <= 2 r_i + skin of it, so a small
  // sphere, however large the largest, looks only at the cells within 2 r_i + skin of its own,
  // and the cells can be a fraction of the largest pair's reach. found(i) appends to out[used...]
  // the pairs (lower index << 32 | higher index) of i with the partners no larger than it: per
  // row of cells along x within reach, one vectorised loop of distance tests into `keep`, then
  // the near ones' places gathered without a branch per candidate into `spot`.
  const double inv_period = 1.0 / period;
  auto found = [&](std::size_t i, std::vector<std::uint64_t>& out, std::size_t used,
                   std::vector<std::int64_t>& keep, std::vector<std::uint32_t>& spot) {
    const Vec3 xi = x[i];
    const double ri = r[i];
    // (Widened by a part in 1e9, far beyond the rounding of the cell indices below.)
    const double reach = (2.0 * ri + skin) * (1.0 + 1e-9);
    const std::uint32_t self = static_cast<std::uint32_t>(i);
    const int x0 = Grid::index(xi.x - reach, grid.lo.x, grid.ix, grid.nx);
    const int x1 = Grid::index(xi.x + reach, grid.lo.x, grid.ix, grid.nx);
    const int z0 = Grid::index(xi.z - reach, grid.lo.z, grid.iz, grid.nz);
    const int z1 = Grid::index(xi.z + reach, grid.lo.z, grid.iz, grid.nz);
    // The rows in y: a periodic axis wraps (every row once when the reach spans the period), a
    // bounded one is clamped like x and z.
    int y0, y1;
    if (grid.periodic_y) {
      y0 = static_cast<int>(std::floor((xi.y - reach - grid.lo.y) * grid.iy));
      y1 = static_cast<int>(std::floor((xi.y + reach - grid.lo.y) * grid.iy));
      if (y1 - y0 + 1 >= grid.ny) y0 = 0, y1 = grid.ny - 1;
    } else {
      y0 = Grid::index(xi.y - reach, grid.lo.y, grid.iy, grid.ny);
      y1 = Grid::index(xi.y + reach, grid.lo.y, grid.iy, grid.ny);
    }
    for (int z = z0; z <= z1; ++z) {
      for (int yy = y0; yy <= y1; ++yy) {
        // y0 >= -ny and y1 < 2 ny: the row's y is yy wrapped once at most.
        const int y = yy < 0 ? yy + grid.ny : (yy >= grid.ny ? yy - grid.ny : yy);
        const std::size_t row = (static_cast<std::size_t>(z) * grid.ny + y) * grid.nx;
        const std::uint32_t lo = cell_start_[row + x0], hi = cell_start_[row + x1 + 1];
        const std::uint32_t len = hi - lo;
        if (len == 0) continue;
        if (out.size() < used + len) out.resize(2 * (used + len));
        if (keep.size() < len) keep.resize(2 * len), spot.resize(2 * len);
        const double* __restrict px = cell_x_.data() + lo;
        const double* __restrict py = cell_y_.data() + lo;
        const double* __restrict pz = cell_z_.data() + lo;
        const double* __restrict pr = cell_r_.data() + lo;
        const std::uint32_t* __restrict items = cell_items_.data() + lo;
        std::int64_t* __restrict near = keep.data();
        // The cut-off r_i + r_j + skin, summed so that it is the same from either member.
        if (grid.periodic_y) {
          for (std::uint32_t q = 0; q < len; ++q) {
            const double dy = nearest_image(xi.y - py[q], period, inv_period);
            const double dx = xi.x - px[q], dz = xi.z - pz[q], cut = (ri + pr[q]) + skin;
            near[q] = (dx * dx + dy * dy + dz * dz < cut * cut) & (pr[q] <= ri) ? 1 : 0;
          }
        } else {
          for (std::uint32_t q = 0; q < len; ++q) {
            const double dx = xi.x - px[q], dy = xi.y - py[q], dz = xi.z - pz[q];
            const double cut = (ri + pr[q]) + skin;
            near[q] = (dx * dx + dy * dy + dz * dz < cut * cut) & (pr[q] <= ri) ? 1 : 0;
          }
        }
        // The near candidates' places, without a branch per candidate, then their pairs. Of two
        // equal radii (both find the pair, and i itself is near), the pair is kept from its
        // lower index.
        std::uint64_t* const dst = out.data();
        std::uint32_t* __restrict at = spot.data();
        std::uint32_t kept = 0;
        for (std::uint32_t q = 0; q < len; ++q) {
          at[kept] = q;
          kept += static_cast<std::uint32_t>(near[q]);
        }
        for (std::uint32_t k = 0; k < kept; ++k) {
          const std::uint32_t q = at[k];
          const std::uint64_t j = items[q];
          dst[used] = j < self ? (j << 32 | self) : (std::uint64_t{self} << 32 | j);
          used += static_cast<std::size_t>(pr[q] < ri || j > self);
        }
      }
    }
    return used;
  };

  // Each thread finds the pairs of a contiguous range of particles, counts them per first
  // member and, once the counts of all are summed in order, places them; then each first
  // member's partners are sorted, so the list is the same for any thread count.
  part_pairs_.resize(static_cast<std::size_t>(parts));
  part_count_.resize(static_cast<std::size_t>(parts));
  new_begin_.resize(n + 1);
#pragma omp parallel num_threads(parts)
  {
    const ThreadRange own = thread_range(n);
    std::vector<std::uint64_t>& out = part_pairs_[own.thread];
    std::vector<std::int64_t> keep;
    std::vector<std::uint32_t> spot;
    std::size_t used = 0;
    for (std::size_t i = own.begin; i < own.end; ++i) used = found(i, out, used, keep, spot);
    std::vector<std::uint32_t>& next = part_count_[own.thread];  // counts, then slots, per i
    next.assign(n, 0);
    for (std::size_t p = 0; p < used; ++p) ++next[out[p] >> 32];
#pragma omp barrier
#pragma omp single
    {
      places_from_counts(part_count_, own.threads, n, new_begin_.data());
      new_j_.resize(new_begin_[n]);
    }
    for (std::size_t p = 0; p < used; ++p)
      new_j_[next[out[p] >> 32]++] = static_cast<std::uint32_t>(out[p]);
#pragma omp barrier
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t* const row = new_j_.data() + new_begin_[i];
      const std::uint32_t len = new_begin_[i + 1] - new_begin_[i];
      for (std::uint32_t a = 1; a < len; ++a) {  // insertion sort: a few partners each
        const std::uint32_t v = row[a];
        std::uint32_t b = a;
        for (; b > 0 && row[b - 1] > v; --b) row[b] = row[b - 1];
        row[b] = v;
      }
    }
  }

  carry_springs(parts);
  index_across_blocks(block, parts);
}

}  // namespace repose::engine
