#include "engine/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <omp.h>

namespace repose::engine {
namespace {

struct Grid {
  int nx, ny, nz;
  double sx, sy, sz;  // cell size per axis
  Vec3 lo;
  bool periodic_y;

  int clamp(int v, int n) const { return v < 0 ? 0 : (v >= n ? n - 1 : v); }
  std::uint32_t cell(Vec3 p) const {
    const int cx = clamp(static_cast<int>(std::floor((p.x - lo.x) / sx)), nx);
    const int cy = clamp(static_cast<int>(std::floor((p.y - lo.y) / sy)), ny);
    const int cz = clamp(static_cast<int>(std::floor((p.z - lo.z) / sz)), nz);
    return static_cast<std::uint32_t>((cz * ny + cy) * nx + cx);
  }
  // The distinct cells around cell c (at most 27). A periodic axis of fewer than three cells
  // reaches the same cell twice; only then are the cells sorted to drop the repeats.
  int around(std::uint32_t c, std::array<std::uint32_t, 27>& out) const {
    const int cx = static_cast<int>(c % nx);
    const int cy = static_cast<int>((c / nx) % ny);
    const int cz = static_cast<int>(c / (nx * ny));
    int k = 0;
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = cz + dz;
      if (z < 0 || z >= nz) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        int y = cy + dy;
        if (periodic_y) {
          y = (y + ny) % ny;
        } else if (y < 0 || y >= ny) {
          continue;
        }
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = cx + dx;
          if (x < 0 || x >= nx) continue;
          out[k++] = static_cast<std::uint32_t>((z * ny + y) * nx + x);
        }
      }
    }
    if (!periodic_y || ny >= 3) return k;
    std::sort(out.begin(), out.begin() + k);
    return static_cast<int>(std::unique(out.begin(), out.begin() + k) - out.begin());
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
                         const CellGridBox& box, double skin, int threads) {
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

  // Appends to out[used...] the partners j > i of particle i closer than r_i + r_j + skin, in
  // cell order. Items of a cell are in index order, so each cell is entered past its last j <= i;
  // every candidate is written and only a near one kept, so the test does not branch.
  auto visit = [&](std::size_t i, std::vector<std::uint32_t>& out, std::size_t used) {
    std::array<std::uint32_t, 27> cells;
    const int nc = grid.around(cell_of_[i], cells);
    std::size_t room = 0;
    for (int c = 0; c < nc; ++c) room += cell_start_[cells[c] + 1] - cell_start_[cells[c]];
    if (out.size() < used + room) out.resize(2 * (used + room));
    std::uint32_t* const dst = out.data();
    const std::uint32_t* const items = cell_items_.data();
    const Vec3 xi = x[i];
    const double ri = r[i];
    for (int c = 0; c < nc; ++c) {
      const std::uint32_t* const first = items + cell_start_[cells[c]];
      const std::uint32_t* const last = items + cell_start_[cells[c] + 1];
      for (const std::uint32_t* it = std::upper_bound(first, last, static_cast<std::uint32_t>(i));
           it != last; ++it) {
        const std::uint32_t j = *it;
        Vec3 d = xi - x[j];
        if (grid.periodic_y) d.y -= period * std::nearbyint(d.y / period);
        const double cut = ri + r[j] + skin;
        dst[used] = j;
        used += norm2(d) < cut * cut ? 1 : 0;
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
    std::size_t used = 0;
    for (std::size_t i = n * tid / nt; i < n * (tid + 1) / nt; ++i) {
      const std::size_t from = used;
      used = visit(i, out, used);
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

  // Transposed index: for each j, the slots where it is the second member, in slot order.
  second_begin_.assign(n + 1, 0);
  for (std::uint32_t j : j_) ++second_begin_[j + 1];
  for (std::size_t i = 0; i < n; ++i) second_begin_[i + 1] += second_begin_[i];
  std::vector<std::uint32_t> fill(second_begin_.begin(), second_begin_.end() - 1);
  entry_of_slot_.resize(j_.size());
  for (std::uint32_t k = 0; k < j_.size(); ++k) entry_of_slot_[k] = fill[j_[k]]++;
}

void NeighborList::renumber(const std::vector<std::uint32_t>& new_of_old) {
  const std::size_t n = new_of_old.size();
  if (begin_.size() != n + 1) return;  // nothing stored for this particle count
  struct Row {
    std::uint64_t key;  // new (first << 32 | second)
    ContactHistory h;
  };
  std::vector<Row> rows;
  rows.reserve(j_.size());
  for (std::size_t a = 0; a < n; ++a) {
    for (std::uint32_t k = begin_[a]; k < begin_[a + 1]; ++k) {
      std::uint64_t p = new_of_old[a], q = new_of_old[j_[k]];
      ContactHistory h = history_[k];
      if (p > q) {
        std::swap(p, q);
        h.xi = -h.xi;
      }
      rows.push_back({p << 32 | q, h});
    }
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.key < b.key; });
  begin_.assign(n + 1, 0);
  for (const Row& r : rows) ++begin_[(r.key >> 32) + 1];
  for (std::size_t i = 0; i < n; ++i) begin_[i + 1] += begin_[i];
  for (std::size_t k = 0; k < rows.size(); ++k) {
    j_[k] = static_cast<std::uint32_t>(rows[k].key & 0xffffffffu);
    history_[k] = rows[k].h;
  }
}

std::vector<PairSpring> NeighborList::springs() const {
  std::vector<PairSpring> out;
  const std::size_t n = begin_.empty() ? 0 : begin_.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = begin_[i]; k < begin_[i + 1]; ++k) {
      const ContactHistory& h = history_[k];
      if (norm2(h.xi) + norm2(h.xi_r) > 0.0)
        out.push_back({static_cast<std::uint32_t>(i), j_[k], h});
    }
  }
  return out;
}

void NeighborList::set_springs(std::size_t n, const std::vector<PairSpring>& springs) {
  begin_.assign(n + 1, 0);
  j_.resize(springs.size());
  history_.resize(springs.size());
  for (const PairSpring& s : springs) ++begin_[s.i + 1];
  for (std::size_t i = 0; i < n; ++i) begin_[i + 1] += begin_[i];
  for (std::size_t k = 0; k < springs.size(); ++k) {
    j_[k] = springs[k].j;
    history_[k] = springs[k].spring;
  }
}

}  // namespace repose::engine
