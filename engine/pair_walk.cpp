#include "engine/pair_walk.hpp"

#include "engine/contact/batch_kernels.hpp"
#include "engine/contact/geometry.hpp"

namespace repose::engine {
namespace {

// One slot at a time. Slots not in contact write only a batch row, which the next one
// overwrites, unless the contact has just broken.
template <bool kPeriodic>
void walk_slots(const PairWalkArrays& a, std::size_t k0, std::size_t k1, ContactBatch& batch,
          PairFlush flush, void* context) {
  const Vec3* const x = a.x;
  const double* const r = a.r;
  const std::uint32_t* const first = a.first;
  const std::uint32_t* const partner = a.partner;
  std::uint8_t* const touching = a.touching;
  ContactHistory* const hist = a.springs;
  PairShare* const share = a.share;
  const std::uint32_t* const share_offset = a.share_offset;
  const double period = a.period, inv_period = a.inv_period;
  std::size_t size = 0;  // 64-bit, as the index of every row store
  // One loop over the slots, each with its first member: a loop per particle would mispredict
  // its exit at nearly every particle (about five slots each, varying). A 64-bit slot index:
  // with a 32-bit one every array of the loop got its own pointer to step.
  for (std::size_t k = k0; k < k1; ++k) {
    const std::uint32_t i = first[k], j = partner[k];
    Vec3 d = x[i] - x[j];
    if constexpr (kPeriodic) d.y = nearest_image(d.y, period, inv_period);
    std::size_t in = spheres_touch(d, r[i], r[j]) ? 1 : 0;
    // Opaque to the optimiser: without this it turns the test into a jump on the comparison,
    // which mispredicts on about a third of the slots.
    asm("" : "+r"(in));
    if (in != touching[k]) [[unlikely]] {  // contact made or broken
      touching[k] = static_cast<std::uint8_t>(in);
      if (in == 0) {
        hist[k] = ContactHistory{};
        share_at(share, share_offset[k]) = PairShare{};
      }
    }
    // Every slot is written to the next batch row (its slot and d; the flush finds its members
    // from the slot); only a touching one advances the row, so the contact test does not branch.
    batch.slot[size] = static_cast<std::uint32_t>(k);
    batch.dx[size] = d.x, batch.dy[size] = d.y, batch.dz[size] = d.z;
    // The flush reads a touching slot's springs: start the load now, for every slot. (Not its
    // share, which the flush writes only when the pair reaches another block: without that
    // prefetch's load per slot, +1 % on one and on two threads.)
    __builtin_prefetch(&hist[k]);
    size += in;
    if (size == ContactBatch::kCapacity) [[unlikely]] {
      flush(context, batch, static_cast<int>(size));
      size = 0;
    }
  }
  flush(context, batch, static_cast<int>(size));
}

}  // namespace

void walk_pairs_portable(const PairWalkArrays& a, std::size_t k0, std::size_t k1,
                         ContactBatch& batch, PairFlush flush, void* context) {
  if (a.periodic) {
    walk_slots<true>(a, k0, k1, batch, flush, context);
  } else {
    walk_slots<false>(a, k0, k1, batch, flush, context);
  }
}

bool walk_pairs_reads_reach() {
#ifdef REPOSE_AVX512_KERNEL
  return avx512_kernel_available();
#else
  return false;
#endif
}

void walk_pairs(const PairWalkArrays& a, std::size_t k0, std::size_t k1, ContactBatch& batch,
                PairFlush flush, void* context) {
#ifdef REPOSE_AVX512_KERNEL
  if (avx512_kernel_available()) {
    walk_pairs_avx512(a, k0, k1, batch, flush, context);
    return;
  }
#endif
  walk_pairs_portable(a, k0, k1, batch, flush, context);
}

}  // namespace repose::engine
