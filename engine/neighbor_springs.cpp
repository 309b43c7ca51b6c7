// The contact springs a NeighborList carries (neighbor_list.hpp): carried over to a newly built
// list, renamed when the particles are renumbered, and read and stored for a saved state; the
// search of the build is in neighbor_list.cpp.
#include <algorithm>
#include <utility>

#include "engine/neighbor_list.hpp"

namespace repose::engine {

void NeighborList::carry_springs(int parts) {
  // The new list (new_begin_, new_j_) takes the springs of the pairs in both: both lists are
  // sorted by (i, j).
  const std::size_t n = new_begin_.size() - 1;
  new_history_.resize(new_j_.size());
  const bool carry = !j_.empty() && begin_.size() == n + 1;
#pragma omp parallel for schedule(static) num_threads(parts)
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
}

void NeighborList::renumber(const std::vector<std::uint32_t>& new_of_old) {
  const std::size_t n = new_of_old.size();
  if (begin_.size() != n + 1) return;  // nothing stored for this particle count
  // The pairs with a spring, renamed (first < second), counted by first member, placed, then
  // sorted by second member within each first member's few.
  struct Row {
    std::uint32_t second;
    ContactHistory h;
  };
  std::vector<std::uint32_t> first_of;
  std::vector<Row> rows;
  for (std::size_t a = 0; a < n; ++a) {
    for (std::uint32_t k = begin_[a]; k < begin_[a + 1]; ++k) {
      ContactHistory h = history_[k];
      if (!has_spring(h)) continue;
      std::uint32_t p = new_of_old[a], q = new_of_old[j_[k]];
      if (p > q) {
        std::swap(p, q);
        h.xi = -h.xi;
      }
      first_of.push_back(p);
      rows.push_back({q, h});
    }
  }
  begin_.assign(n + 1, 0);
  for (std::uint32_t p : first_of) ++begin_[p + 1];
  for (std::size_t i = 0; i < n; ++i) begin_[i + 1] += begin_[i];
  std::vector<Row> placed(rows.size());
  {
    std::vector<std::uint32_t> fill(begin_.begin(), begin_.end() - 1);
    for (std::size_t k = 0; k < rows.size(); ++k) placed[fill[first_of[k]]++] = rows[k];
  }
  j_.resize(placed.size());
  history_.resize(placed.size());
  for (std::size_t i = 0; i < n; ++i) {
    std::sort(placed.begin() + begin_[i], placed.begin() + begin_[i + 1],
              [](const Row& x, const Row& y) { return x.second < y.second; });
    for (std::uint32_t k = begin_[i]; k < begin_[i + 1]; ++k) {
      j_[k] = placed[k].second;
      history_[k] = placed[k].h;
    }
  }
}

std::vector<PairSpring> NeighborList::springs() const {
  std::vector<PairSpring> out;
  const std::size_t n = begin_.empty() ? 0 : begin_.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = begin_[i]; k < begin_[i + 1]; ++k) {
      const ContactHistory& h = history_[k];
      if (has_spring(h)) out.push_back({static_cast<std::uint32_t>(i), j_[k], h});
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
