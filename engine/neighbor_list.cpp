#include "engine/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <omp.h>

#include "engine/contact/geometry.hpp"

namespace repose::engine {
namespace {

struct Grid {
  int nx, ny, nz;
  double sx, sy, sz;  // cell size per axis
  Vec3 lo;
  bool periodic_y;

  // The cell of coordinate v along an axis starting at `from` with n cells of size s (clamped to
  // the edge cells): monotone in v, so the cells of [v - a, v + a] are those from
  // index(v - a) to index(v + a).
  static int index(double v, double from, double s, int n) {
    const int c = static_cast<int>(std::floor((v - from) / s));
    return c < 0 ? 0 : (c >= n ? n - 1 : c);
  }
  std::uint32_t cell(Vec3 p) const {
    const int cx = index(p.x, lo.x, sx, nx);
    const int cy = index(p.y, lo.y, sy, ny);
    const int cz = index(p.z, lo.z, sz, nz);
    return static_cast<std::uint32_t>((cz * ny + cy) * nx + cx);
  }
};

// Cells at least `cell` wide; widened when the box is so sparse that the grid would hold more
// than a few cells per particle (wider cells stay correct, they only add candidates).
Grid make_grid(const CellGridBox& box, double cell, std::size_t particles) {
  Grid g{};
  g.lo = box.lo;
  g.periodic_y = box.periodic_y;
  const double max_cells = 4.0 * static_cast<double>(particles) + 64.0;
  auto count = [&cell](double extent) { return std::max(1, static_cast<int>(extent / cell)); };
  for (;;) {
    g.nx = count(box.hi.x - box.lo.x);
    g.ny = count(box.hi.y - box.lo.y);
    g.nz = count(box.hi.z - box.lo.z);
    if (static_cast<double>(g.nx) * g.ny * g.nz <= max_cells) break;
    cell *= 1.25;
  }
  g.sx = (box.hi.x - box.lo.x) / g.nx;
  g.sy = (box.hi.y - box.lo.y) / g.ny;
  g.sz = (box.hi.z - box.lo.z) / g.nz;
  return g;
}

}  // namespace

void NeighborList::build(const std::vector<Vec3>& x, const std::vector<double>& r,
                         const CellGridBox& box, double skin, int threads, std::size_t block) {
  const std::size_t n = x.size();
  double r_max = 0.0;
  for (double ri : r) r_max = std::max(r_max, ri);
  const Grid grid = make_grid(box, 2.0 * r_max + skin, n);
  const double period = box.hi.y - box.lo.y;
  const std::size_t ncell = static_cast<std::size_t>(grid.nx) * grid.ny * grid.nz;

  // Counting sort of particles into cells; within a cell, particles stay in index order.
  cell_of_.resize(n);
  cell_start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of_[i] = grid.cell(x[i]);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  {
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      cell_items_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  }

  // The cells' particles laid out in cell order (positions and radii side by side), so that the
  // candidates of a row of cells are one contiguous run of memory.
  cell_x_.resize(n), cell_y_.resize(n), cell_z_.resize(n), cell_r_.resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    const std::uint32_t j = cell_items_[q];
    cell_x_[q] = x[j].x, cell_y_[q] = x[j].y, cell_z_[q] = x[j].z, cell_r_[q] = r[j];
  }

  // Appends to out[used...] the partners j > i of particle i closer than r_i + r_j + skin. The
  // cells around i's form up to nine rows of three cells along x, each a contiguous run in cell
  // order: a run's distance tests are one vectorised loop into `keep`, and a second loop keeps
  // the near partners after i, without branching.
  const double inv_period = 1.0 / period;
  auto visit = [&](std::size_t i, std::vector<std::uint32_t>& out, std::size_t used,
                   std::vector<std::int64_t>& keep) {
    const std::uint32_t c = cell_of_[i];
    const int cx = static_cast<int>(c % grid.nx);
    const int cy = static_cast<int>((c / grid.nx) % grid.ny);
    const int cz = static_cast<int>(c / (grid.nx * grid.ny));
    // A partner lies within reach = r_i + r_max + skin of x_i along each axis: of the cells
    // around, only those overlapping [x_i - reach, x_i + reach] (a small particle away from its
    // cell's faces skips a layer of them).
    const Vec3 xi = x[i];
    const double reach = r[i] + r_max + skin;
    const std::uint32_t self = static_cast<std::uint32_t>(i);
    auto span = [](int c, int from_reach, int to_reach, int* lo, int* hi) {
      *lo = std::max(c - 1, from_reach);
      *hi = std::min(c + 1, to_reach);
    };
    int x0, x1, z0, z1;
    span(cx, Grid::index(xi.x - reach, grid.lo.x, grid.sx, grid.nx),
         Grid::index(xi.x + reach, grid.lo.x, grid.sx, grid.nx), &x0, &x1);
    span(cz, Grid::index(xi.z - reach, grid.lo.z, grid.sz, grid.nz),
         Grid::index(xi.z + reach, grid.lo.z, grid.sz, grid.nz), &z0, &z1);
    // The distinct rows in y. A periodic axis wraps (all three rows; fewer than three cells reach
    // one twice); a bounded one is trimmed like x and z.
    std::array<int, 3> ys;
    int nys = 0;
    if (grid.periodic_y) {
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = (cy + dy + grid.ny) % grid.ny;
        if (std::find(ys.begin(), ys.begin() + nys, y) == ys.begin() + nys) ys[nys++] = y;
      }
    } else {
      int y0, y1;
      span(cy, Grid::index(xi.y - reach, grid.lo.y, grid.sy, grid.ny),
           Grid::index(xi.y + reach, grid.lo.y, grid.sy, grid.ny), &y0, &y1);
      for (int y = y0; y <= y1; ++y) ys[nys++] = y;
    }
    const double ri_skin = r[i] + skin;  // the cut-off is ri_skin + r_j
    for (int z = z0; z <= z1; ++z) {
      for (int k = 0; k < nys; ++k) {
        const std::size_t row = (static_cast<std::size_t>(z) * grid.ny + ys[k]) * grid.nx;
        // Past the row's leading cells that hold no index above i (their items are in index
        // order, so a cell's last is its largest; after a spatial sort, whole rows below i).
        int first = x0;
        while (first <= x1 && (cell_start_[row + first] == cell_start_[row + first + 1] ||
                               cell_items_[cell_start_[row + first + 1] - 1] <= self))
          ++first;
        if (first > x1) continue;
        const std::uint32_t lo = cell_start_[row + first], hi = cell_start_[row + x1 + 1];
        const std::uint32_t len = hi - lo;
        if (out.size() < used + len) out.resize(2 * (used + len));
        if (keep.size() < len) keep.resize(2 * len);
        const double* __restrict px = cell_x_.data() + lo;
        const double* __restrict py = cell_y_.data() + lo;
        const double* __restrict pz = cell_z_.data() + lo;
        const double* __restrict pr = cell_r_.data() + lo;
        std::int64_t* __restrict near = keep.data();
        if (grid.periodic_y) {
          for (std::uint32_t q = 0; q < len; ++q) {
            const double dy = nearest_image(xi.y - py[q], period, inv_period);
            const double dx = xi.x - px[q], dz = xi.z - pz[q], cut = ri_skin + pr[q];
            near[q] = dx * dx + dy * dy + dz * dz < cut * cut ? 1 : 0;
          }
        } else {
          for (std::uint32_t q = 0; q < len; ++q) {
            const double dx = xi.x - px[q], dy = xi.y - py[q], dz = xi.z - pz[q];
            const double cut = ri_skin + pr[q];
            near[q] = dx * dx + dy * dy + dz * dz < cut * cut ? 1 : 0;
          }
        }
        const std::uint32_t* const items = cell_items_.data() + lo;
        std::uint32_t* const dst = out.data();
        auto keep_near = [&](std::uint32_t q) {
          const std::uint32_t j = items[q];
          dst[used] = j;
          used += static_cast<std::size_t>(near[q] & (j > self ? 1 : 0));
        };
        // About one candidate in thirty is near: groups of four with none are passed over.
        std::uint32_t q = 0;
        for (; q + 4 <= len; q += 4) {
          if ((near[q] | near[q + 1] | near[q + 2] | near[q + 3]) == 0) continue;
          for (std::uint32_t u = q; u < q + 4; ++u) keep_near(u);
        }
        for (; q < len; ++q) keep_near(q);
      }
    }
    return used;
  };

  // One visit per particle: each thread appends the sorted partners of its contiguous range to
  // its own buffer, then the buffers are laid end to end (in particle order, whatever the count).
  const int parts = threads < 1 ? 1 : threads;
  part_j_.resize(static_cast<std::size_t>(parts));
  count_.resize(n);  // every entry is written by the visit below
#pragma omp parallel num_threads(parts)
  {
    const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t tid = static_cast<std::size_t>(omp_get_thread_num());
    std::vector<std::uint32_t>& out = part_j_[tid];
    std::vector<std::int64_t> keep;
    std::size_t used = 0;
    for (std::size_t i = n * tid / nt; i < n * (tid + 1) / nt; ++i) {
      const std::size_t from = used;
      used = visit(i, out, used, keep);
      std::sort(out.begin() + static_cast<std::ptrdiff_t>(from),
                out.begin() + static_cast<std::ptrdiff_t>(used));
      count_[i] = static_cast<std::uint32_t>(used - from);
    }
#pragma omp barrier
#pragma omp single
    {
      new_begin_.assign(n + 1, 0);
      for (std::size_t i = 0; i < n; ++i) new_begin_[i + 1] = new_begin_[i] + count_[i];
      new_j_.resize(new_begin_[n]);
    }
    std::copy(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(used),
              new_j_.begin() + new_begin_[n * tid / nt]);
  }

  // Carry contact history over: both lists are sorted by (i, j).
  new_history_.resize(new_j_.size());
  const bool carry = !j_.empty() && begin_.size() == n + 1;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    std::fill(new_history_.begin() + new_begin_[i], new_history_.begin() + new_begin_[i + 1],
              ContactHistory{});
    if (carry) {
      std::uint32_t a = begin_[i], b = new_begin_[i];
      const std::uint32_t ae = begin_[i + 1], be = new_begin_[i + 1];
      while (a < ae && b < be) {
        if (j_[a] < new_j_[b]) {
          ++a;
        } else if (new_j_[b] < j_[a]) {
          ++b;
        } else {
          new_history_[b++] = history_[a++];
        }
      }
    }
  }
  begin_.swap(new_begin_);
  j_.swap(new_j_);
  history_.swap(new_history_);

  // Transposed index: for each j, the slots across blocks where it is the second member, in
  // slot order. Each thread counts, then places, the slots of a contiguous range of first
  // members; j's entries from one thread follow those from the threads before it, so the order
  // is the slots' for any thread count.
  auto across = [block](std::size_t i, std::size_t j) {
    return block == 0 || i / block != j / block;
  };
  second_begin_.assign(n + 1, 0);
  entry_of_slot_.resize(j_.size());
  first_of_slot_.resize(j_.size());
  part_count_.resize(static_cast<std::size_t>(parts));
#pragma omp parallel num_threads(parts)
  {
    const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t tid = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t i0 = n * tid / nt, i1 = n * (tid + 1) / nt;
    std::vector<std::uint32_t>& next = part_count_[tid];  // counts, then next entries, per j
    next.assign(n, 0);
    for (std::size_t i = i0; i < i1; ++i) {
      for (std::uint32_t k = begin_[i]; k < begin_[i + 1]; ++k)
        if (across(i, j_[k])) ++next[j_[k]];
    }
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t j = 0; j < n; ++j) {
        std::uint32_t at = second_begin_[j];
        for (std::size_t u = 0; u < nt; ++u) {
          const std::uint32_t c = part_count_[u][j];
          part_count_[u][j] = at;
          at += c;
        }
        second_begin_[j + 1] = at;
      }
      second_of_entry_.resize(second_begin_[n]);
    }
    const std::uint32_t none = second_begin_[n];
    for (std::size_t i = i0; i < i1; ++i) {
      for (std::uint32_t k = begin_[i]; k < begin_[i + 1]; ++k) {
        const std::uint32_t j = j_[k];
        first_of_slot_[k] = static_cast<std::uint32_t>(i);
        entry_of_slot_[k] = none;
        if (across(i, j)) {
          entry_of_slot_[k] = next[j]++;
          second_of_entry_[entry_of_slot_[k]] = j;
        }
      }
    }
  }
}

}  // namespace repose::engine
