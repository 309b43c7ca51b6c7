// The pair pass's walk over neighbour-list slots (DemSystem, engine/dem_forces.cpp): each slot's
// contact test, the bookkeeping of contacts made and broken, and the batch rows of the touching
// slots, handed on 64 at a time. Two builds of one walk: eight slots at a time with AVX-512 where
// the CPU has it, else one at a time; both hand on the same rows in the same batches (a test
// checks it). SI units. Pure apart from the arrays passed in; one walk per thread and block.
#pragma once

#include <cstddef>
#include <cstdint>

#include "engine/contact/batch.hpp"
#include "engine/contact/params.hpp"
#include "engine/vec3.hpp"

namespace repose::engine {

// A particle's position [m] and radius [m] in one 32-byte record, which the AVX-512 walk loads
// whole: DemSystem refreshes them at every drift and rebuild where that walk runs.
struct alignas(32) PairReach {
  double x, y, z, r;
};

// Force [N] and torque [N m] of a particle-particle contact on its pair's second member, kept
// per transposed list entry (zero unless the pair touches) for the pairs whose members lie in
// different pair-pass blocks; one 48-byte record, so a contact's share is mostly one cache line.
struct PairShare {
  Vec3 force;
  Vec3 torque;
};

// The share at a byte offset into the transposed shares (a slot's one load, no multiply by 48).
inline PairShare& share_at(PairShare* share, std::uint32_t offset) {
  return *reinterpret_cast<PairShare*>(reinterpret_cast<char*>(share) + offset);
}

// What a walk reads and writes, per particle and per slot (the neighbour list's arrays).
struct PairWalkArrays {
  const Vec3* x;                       // per particle: position, read by the portable build,
  const double* r;                     // and radius
  const PairReach* reach;              // the same in one record, read by the AVX-512 build
  const std::uint32_t* first;          // per slot: its first member
  const std::uint32_t* partner;        // per slot: its second member
  std::uint8_t* touching;              // per slot: in contact at the last evaluation
  ContactHistory* springs;             // per slot, cleared when its contact breaks
  PairShare* share;                    // the transposed shares, cleared alike
  const std::uint32_t* share_offset;   // per slot: its share's byte offset in share
  bool periodic = false;               // minimum image along y with this period:
  double period = 0.0;                 // [m]
  double inv_period = 0.0;             // [1/m]
};

// Called with the batch's first `size` rows filled in (slot, dx, dy, dz: x_first - x_second),
// ContactBatch::kCapacity at a time in slot order and once at the end with the rest (maybe 0).
using PairFlush = void (*)(void* context, ContactBatch& batch, int size);

// Walks the slots [k0, k1): a slot whose contact broke since its last evaluation gets its
// touching flag, springs and share cleared, one just made its flag set; the touching ones become
// rows of `batch`, handed to flush(context, ...). Picks the AVX-512 build where the CPU has it.
void walk_pairs(const PairWalkArrays& a, std::size_t k0, std::size_t k1, ContactBatch& batch,
                PairFlush flush, void* context);

// True when walk_pairs runs the AVX-512 build, the one that reads PairWalkArrays::reach.
bool walk_pairs_reads_reach();

// The two builds behind walk_pairs, exposed so that a test can check they agree.
void walk_pairs_portable(const PairWalkArrays& a, std::size_t k0, std::size_t k1,
                         ContactBatch& batch, PairFlush flush, void* context);
#ifdef REPOSE_AVX512_KERNEL
// Call only when avx512_kernel_available() (engine/contact/batch_kernels.hpp).
void walk_pairs_avx512(const PairWalkArrays& a, std::size_t k0, std::size_t k1,
                       ContactBatch& batch, PairFlush flush, void* context);
#endif

}  // namespace repose::engine
