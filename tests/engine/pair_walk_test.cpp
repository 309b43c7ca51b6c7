// The pair walk (engine/pair_walk.hpp) against a slot-by-slot reading of its contract: the rows
// it hands on are the touching slots in slot order with x_first - x_second (the minimum image
// when periodic), in batches of ContactBatch::kCapacity; a contact broken since the last
// evaluation has its flag, springs and share cleared, one just made its flag set, and nothing
// else changes. Its AVX-512 build must hand on the same bits in the same batches.
#include "engine/pair_walk.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "engine/contact/batch_kernels.hpp"
#include "engine/contact/geometry.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/random.hpp"

namespace repose::engine {
namespace {

// A polydisperse cloud (radii 0.5-2 mm, dense enough that about a third of the listed pairs
// touch), its neighbour list, and per-slot state: random touching flags, non-zero springs and
// shares, so that the walk finds contacts made, kept and broken.
struct Scene {
  std::vector<Vec3> x;
  std::vector<double> r;
  std::vector<PairReach> reach;  // x and r again, for the AVX-512 build
  NeighborList list;
  std::vector<std::uint8_t> touching;
  std::vector<ContactHistory> springs;
  std::vector<PairShare> share;
  std::vector<std::uint32_t> share_offset;
  double period = 0.0;
  bool periodic = false;

  PairWalkArrays arrays() {
    PairWalkArrays a;
    a.x = x.data(), a.r = r.data();
    a.reach = reach.data();
    a.first = list.first_members(), a.partner = list.partners();
    a.touching = touching.data();
    a.springs = springs.data();
    a.share = share.data();
    a.share_offset = share_offset.data();
    a.periodic = periodic;
    a.period = period, a.inv_period = 1.0 / period;
    return a;
  }
};

Scene scene(std::uint64_t seed, bool periodic) {
  Random rng(seed);
  Scene s;
  s.periodic = periodic;
  s.period = 0.012;
  std::vector<Vec3>& x = s.x;
  std::vector<double>& r = s.r;
  for (int i = 0; i < 700; ++i) {
    r.push_back(0.5e-3 * (1.0 + 3.0 * rng.uniform()));
    x.push_back({0.02 * rng.uniform(), -0.006 + 0.012 * rng.uniform(), 0.01 * rng.uniform()});
    s.reach.push_back({x.back().x, x.back().y, x.back().z, r.back()});
  }
  CellGridBox box;
  box.lo = {0.0, -0.006, 0.0};
  box.hi = {0.02, 0.006, 0.01};
  box.periodic_y = periodic;
  s.list.build(x, r, box, 0.6e-3, 1, 64);
  const std::size_t slots = s.list.pairs();
  s.share.resize(s.list.transposed_size() + 1);
  for (PairShare& p : s.share) p = {{1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}};
  for (std::size_t k = 0; k < slots; ++k) {
    s.touching.push_back(rng.uniform() < 0.4 ? 1 : 0);
    s.springs.push_back({{1e-6 * rng.uniform(), 2e-6, 3e-6}, {4e-6, 5e-6 * rng.uniform(), 6e-6}});
    s.share_offset.push_back(
        static_cast<std::uint32_t>(s.list.transposed_entries()[k] * sizeof(PairShare)));
  }
  return s;
}

// What a walk handed on: every row, and the size of every batch.
struct Rows {
  std::vector<std::uint32_t> slot;
  std::vector<double> dx, dy, dz;
  std::vector<int> batches;
};

void record(void* context, ContactBatch& batch, int size) {
  Rows& rows = *static_cast<Rows*>(context);
  rows.batches.push_back(size);
  for (int c = 0; c < size; ++c) {
    rows.slot.push_back(batch.slot[c]);
    rows.dx.push_back(batch.dx[c]), rows.dy.push_back(batch.dy[c]), rows.dz.push_back(batch.dz[c]);
  }
}

using Walk = void (*)(const PairWalkArrays&, std::size_t, std::size_t, ContactBatch&, PairFlush,
                      void*);

Rows run(Walk walk, Scene& s, std::size_t k0, std::size_t k1) {
  Rows rows;
  ContactBatch batch;
  walk(s.arrays(), k0, k1, batch, record, &rows);
  return rows;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

bool is_zero(const ContactHistory& h) {
  return !has_spring(h);
}

class PairWalkTest : public ::testing::TestWithParam<bool> {};

TEST_P(PairWalkTest, PortableWalkKeepsItsContract) {
  const bool periodic = GetParam();
  Scene s = scene(periodic ? 11 : 7, periodic);
  const Scene before = s;
  const std::size_t slots = s.list.pairs();
  ASSERT_GT(slots, 1000u);
  const std::size_t k0 = 3, k1 = slots - 5;  // neither end on a multiple of eight
  const Rows rows = run(walk_pairs_portable, s, k0, k1);

  std::size_t row = 0, touching_now = 0, broken = 0, made = 0;
  for (std::size_t k = 0; k < slots; ++k) {
    const bool inside = k >= k0 && k < k1;
    const std::uint32_t i = s.list.first_members()[k], j = s.list.partners()[k];
    Vec3 d = s.x[i] - s.x[j];
    if (periodic) d.y = nearest_image(d.y, s.period, 1.0 / s.period);
    const bool touch = inside ? spheres_touch(d, s.r[i], s.r[j]) : before.touching[k] != 0;
    EXPECT_EQ(s.touching[k], touch ? 1 : 0) << "slot " << k;
    const bool was = before.touching[k] != 0;
    const ContactHistory& h = s.springs[k];
    const PairShare& sh = *reinterpret_cast<const PairShare*>(
        reinterpret_cast<const char*>(s.share.data()) + s.share_offset[k]);
    if (inside && was && !touch) {
      ++broken;
      EXPECT_TRUE(is_zero(h)) << "slot " << k;
      EXPECT_EQ(sh.force.x, 0.0);
      EXPECT_EQ(sh.torque.z, 0.0);
    } else {
      EXPECT_EQ(std::memcmp(&h, &before.springs[k], sizeof h), 0) << "slot " << k;
    }
    if (inside && touch && !was) ++made;
    if (inside && touch) {
      ++touching_now;
      ASSERT_LT(row, rows.slot.size());
      EXPECT_EQ(rows.slot[row], k);
      EXPECT_EQ(rows.dx[row], d.x);
      EXPECT_EQ(rows.dy[row], d.y);
      EXPECT_EQ(rows.dz[row], d.z);
      ++row;
    }
  }
  EXPECT_EQ(row, rows.slot.size());
  // A real mix of contacts: many touching, and some made and broken.
  EXPECT_GT(touching_now, slots / 5);
  EXPECT_GT(broken, 10u);
  EXPECT_GT(made, 10u);
  // Full batches, then the rest.
  ASSERT_FALSE(rows.batches.empty());
  for (std::size_t b = 0; b + 1 < rows.batches.size(); ++b)
    EXPECT_EQ(rows.batches[b], ContactBatch::kCapacity);
  EXPECT_LT(rows.batches.back(), ContactBatch::kCapacity);
}

TEST_P(PairWalkTest, Avx512WalkMatchesThePortableOneBitForBit) {
#ifndef REPOSE_AVX512_KERNEL
  GTEST_SKIP() << "this build has no AVX-512 walk";
#else
  if (!avx512_kernel_available()) GTEST_SKIP() << "this CPU has no x86-64-v4";
  const bool periodic = GetParam();
  const Scene start = scene(periodic ? 5 : 3, periodic);
  const std::size_t slots = start.list.pairs();
  // Ranges of every length modulo eight, and the whole list.
  for (std::size_t k0 : {std::size_t{0}, std::size_t{1}, std::size_t{6}}) {
    for (std::size_t k1 : {slots, slots - 1, slots - 3, slots - 7, k0 + 5, k0 + 64, k0 + 71}) {
      Scene a = start, b = start;
      const Rows portable = run(walk_pairs_portable, a, k0, k1);
      const Rows vector = run(walk_pairs_avx512, b, k0, k1);
      EXPECT_EQ(vector.batches, portable.batches) << k0 << ".." << k1;
      EXPECT_EQ(vector.slot, portable.slot) << k0 << ".." << k1;
      EXPECT_TRUE(same_bits(vector.dx, portable.dx) && same_bits(vector.dy, portable.dy) &&
                  same_bits(vector.dz, portable.dz))
          << k0 << ".." << k1;
      EXPECT_EQ(b.touching, a.touching);
      EXPECT_EQ(std::memcmp(b.springs.data(), a.springs.data(),
                            a.springs.size() * sizeof(ContactHistory)),
                0);
      EXPECT_EQ(std::memcmp(b.share.data(), a.share.data(), a.share.size() * sizeof(PairShare)),
                0);
    }
  }
#endif
}

INSTANTIATE_TEST_SUITE_P(BoundedAndPeriodic, PairWalkTest, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "Periodic" : "Bounded"; });

}  // namespace
}  // namespace repose::engine
