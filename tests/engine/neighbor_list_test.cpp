// NeighborList against brute force: every pair closer than r_i + r_j + skin, once, i < j, sorted
// by partner, for a polydisperse 1:4 mixture (the paper's size ratio) in a bounded and in a
// periodic box, with particles outside the box, at one and at two threads, also among equal radii
// and across a period shorter than the search; the springs carried to the same pairs at the next
// build; and the transposed index of the pairs across blocks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "engine/contact/geometry.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/random.hpp"

namespace repose::engine {
namespace {

struct Cloud {
  std::vector<Vec3> x;
  std::vector<double> r;
  CellGridBox box;
};

// n spheres of radius 0.5-2 mm in a 4 x 3 x 2 cm box; when `periodic`, y wraps (positions kept in
// [lo.y, hi.y)); a few percent lie up to 2 mm outside the box in x and z.
Cloud cloud(std::uint64_t seed, int n, bool periodic) {
  Random rng(seed);
  Cloud c;
  c.box.lo = {0.0, -0.015, 0.0};
  c.box.hi = {0.04, 0.015, 0.02};
  c.box.periodic_y = periodic;
  for (int i = 0; i < n; ++i) {
    c.r.push_back(0.5e-3 * (1.0 + 3.0 * rng.uniform()));
    Vec3 p{0.04 * rng.uniform(), -0.015 + 0.03 * rng.uniform(), 0.02 * rng.uniform()};
    if (i % 29 == 0) p.x = -2e-3 * rng.uniform();
    if (i % 31 == 0) p.z = 0.02 + 2e-3 * rng.uniform();
    c.x.push_back(p);
  }
  return c;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> brute_force(const Cloud& c, double skin) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  const double period = c.box.hi.y - c.box.lo.y;
  for (std::uint32_t i = 0; i < c.x.size(); ++i)
    for (std::uint32_t j = i + 1; j < c.x.size(); ++j) {
      Vec3 d = c.x[i] - c.x[j];
      if (c.box.periodic_y) d.y = nearest_image(d.y, period, 1.0 / period);
      const double cut = c.r[i] + c.r[j] + skin;
      if (norm2(d) < cut * cut) pairs.insert({i, j});
    }
  return pairs;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> listed(const NeighborList& list, std::size_t n) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = list.begin(i); k < list.begin(i + 1); ++k) {
      EXPECT_GT(list.partner(k), i);
      EXPECT_EQ(list.first_members()[k], i) << "slot " << k;
      if (k > list.begin(i)) {
        EXPECT_GT(list.partner(k), list.partner(k - 1)) << "sorted";
      }
      pairs.insert({static_cast<std::uint32_t>(i), list.partner(k)});
    }
  return pairs;
}

TEST(NeighborList, ListsExactlyThePairsWithinTheSkin) {
  const double skin = 0.5e-3;
  for (bool periodic : {false, true})
    for (int threads : {1, 2}) {
      const Cloud c = cloud(periodic ? 5 : 7, 3000, periodic);
      NeighborList list;
      list.build(c.x, c.r, c.box, skin, threads);
      const auto expected = brute_force(c, skin);
      ASSERT_GT(expected.size(), 1000u);
      EXPECT_EQ(list.pairs(), expected.size()) << "periodic " << periodic;
      EXPECT_EQ(listed(list, c.x.size()), expected) << "periodic " << periodic;
    }
}

// The list finds each pair from its larger member, and of two equal radii from one of them: a
// monodisperse cloud (every pair a tie) must list each pair once, as must a box whose period in
// y is shorter than two reaches (every row of cells wraps into the search).
TEST(NeighborList, ListsEachPairOnceAmongEqualRadiiAndAcrossAShortPeriod) {
  const double skin = 0.5e-3;
  for (bool periodic : {false, true})
    for (int threads : {1, 2}) {
      Cloud equal = cloud(13, 3000, periodic);
      for (double& r : equal.r) r = 1.0e-3;
      Cloud narrow = cloud(17, 600, true);
      narrow.box.lo.y = -0.003, narrow.box.hi.y = 0.003;
      for (Vec3& p : narrow.x) p.y = -0.003 + std::fmod(p.y + 0.015, 0.006);
      for (const Cloud* c : {&equal, &narrow}) {
        NeighborList list;
        list.build(c->x, c->r, c->box, skin, threads);
        const auto expected = brute_force(*c, skin);
        ASSERT_GT(expected.size(), 500u);
        EXPECT_EQ(list.pairs(), expected.size()) << "periodic " << periodic;
        EXPECT_EQ(listed(list, c->x.size()), expected) << "periodic " << periodic;
      }
    }
}

TEST(NeighborList, ARebuildCarriesEachSpringToItsPair) {
  Cloud c = cloud(9, 2000, true);
  const double skin = 0.5e-3;
  NeighborList list;
  list.build(c.x, c.r, c.box, skin, 2);
  // Mark every slot's spring with its pair.
  auto mark = [](std::uint32_t i, std::uint32_t j) {
    return ContactHistory{Vec3{1.0 * i, 1.0 * j, 1.0}, Vec3{}};
  };
  for (std::size_t i = 0; i < c.x.size(); ++i)
    for (std::uint32_t k = list.begin(i); k < list.begin(i + 1); ++k)
      list.history()[k] = mark(static_cast<std::uint32_t>(i), list.partner(k));
  const auto before = listed(list, c.x.size());
  Random rng(4);
  for (Vec3& p : c.x) p.x += 0.4e-3 * (rng.uniform() - 0.5);
  list.build(c.x, c.r, c.box, skin, 2);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < c.x.size(); ++i)
    for (std::uint32_t k = list.begin(i); k < list.begin(i + 1); ++k) {
      const std::uint32_t j = list.partner(k);
      const ContactHistory& h = list.history()[k];
      if (before.count({static_cast<std::uint32_t>(i), j})) {
        ++kept;
        EXPECT_EQ(h.xi.x, 1.0 * i);
        EXPECT_EQ(h.xi.y, 1.0 * j);
      } else {
        EXPECT_EQ(norm2(h.xi), 0.0) << "a new pair starts without a spring";
      }
    }
  EXPECT_GT(kept, before.size() / 2);
}

// The transposed index lists, for each particle j, exactly the slots where j is the second
// member and the first lies in another block, in slot order; the others point at the spare
// entry past them.
TEST(NeighborList, TransposesThePairsAcrossBlocks) {
  const Cloud c = cloud(11, 3000, false);
  for (std::size_t block :
       {std::size_t{0}, std::size_t{64}, std::size_t{1000}, std::size_t{1024}}) {
    NeighborList list;
    list.build(c.x, c.r, c.box, 0.5e-3, 2, block);
    const std::size_t n = c.x.size();
    auto across = [&](std::size_t i, std::size_t j) {
      return block == 0 || i / block != j / block;
    };
    std::vector<std::vector<std::uint32_t>> expected(n);
    std::size_t cross = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = list.begin(i); k < list.begin(i + 1); ++k) {
        if (across(i, list.partner(k))) {
          expected[list.partner(k)].push_back(k);
          ++cross;
        } else {
          EXPECT_EQ(list.transposed_entries()[k], list.transposed_size()) << "slot " << k;
        }
      }
    ASSERT_EQ(list.transposed_size(), cross) << "block " << block;
    if (block == 0) {
      EXPECT_EQ(cross, list.pairs());
    } else {
      EXPECT_LT(cross, list.pairs());
    }
    std::vector<std::uint32_t> slot_of_entry(cross);
    for (std::uint32_t k = 0; k < list.pairs(); ++k)
      if (list.transposed_entries()[k] < cross) slot_of_entry[list.transposed_entries()[k]] = k;
    for (std::size_t j = 0; j < n; ++j) {
      const std::vector<std::uint32_t> got(slot_of_entry.begin() + list.second_begins()[j],
                                           slot_of_entry.begin() + list.second_begins()[j + 1]);
      EXPECT_EQ(got, expected[j]) << "particle " << j << ", block " << block;
      for (std::uint32_t q = list.second_begins()[j]; q < list.second_begins()[j + 1]; ++q)
        EXPECT_EQ(list.second_members()[q], j) << "entry " << q;
    }
  }
}

}  // namespace
}  // namespace repose::engine
