// walk_pairs for x86-64-v4 (AVX-512): eight slots at a time. Built only on x86-64 and called
// only where the CPU has it (pair_walk.cpp); everything here but the walk has internal linkage
// (tests/engine/avx512_exports_check.sh).
#include <immintrin.h>

#include "engine/pair_walk.hpp"

namespace repose::engine {
namespace {

constexpr std::size_t kLanes = 8;

// share_at's own copy (pair_walk.hpp), so that no header's inline function is emitted here.
inline PairShare& share_record(PairShare* share, std::uint32_t offset) {
  return *reinterpret_cast<PairShare*>(reinterpret_cast<char*>(share) + offset);
}

// The records of particles idx[0, lanes) as columns x, y, z, r: two records per register, then
// two rounds of two-source permutes. Lanes past `lanes` repeat the last record.
inline void load_reach(const PairReach* reach, const std::uint32_t* idx, std::size_t lanes,
                       __m512d& x, __m512d& y, __m512d& z, __m512d& r) {
  const __m512i xy = _mm512_setr_epi64(0, 4, 8, 12, 1, 5, 9, 13);   // x0..x3 y0..y3
  const __m512i zr = _mm512_setr_epi64(2, 6, 10, 14, 3, 7, 11, 15);  // z0..z3 r0..r3
  const __m512i lo = _mm512_setr_epi64(0, 1, 2, 3, 8, 9, 10, 11);
  const __m512i hi = _mm512_setr_epi64(4, 5, 6, 7, 12, 13, 14, 15);
  const std::size_t last = lanes - 1;
  __m512d q[4];
  for (std::size_t h = 0; h < 4; ++h) {
    const std::size_t l0 = 2 * h < last ? 2 * h : last, l1 = 2 * h + 1 < last ? 2 * h + 1 : last;
    // (A masked broadcast rather than vinsertf64x4, whose GCC 12 intrinsic warns of an
    // undefined operand.)
    q[h] = _mm512_mask_broadcast_f64x4(_mm512_castpd256_pd512(_mm256_load_pd(&reach[idx[l0]].x)),
                                       0xf0, _mm256_load_pd(&reach[idx[l1]].x));
  }
  const __m512d a = _mm512_permutex2var_pd(q[0], xy, q[1]);
  const __m512d b = _mm512_permutex2var_pd(q[2], xy, q[3]);
  const __m512d c = _mm512_permutex2var_pd(q[0], zr, q[1]);
  const __m512d d = _mm512_permutex2var_pd(q[2], zr, q[3]);
  x = _mm512_permutex2var_pd(a, lo, b);
  y = _mm512_permutex2var_pd(a, hi, b);
  z = _mm512_permutex2var_pd(c, lo, d);
  r = _mm512_permutex2var_pd(c, hi, d);
}

// nearest_image (engine/contact/geometry.hpp), lane by lane with the same roundings.
inline __m512d nearest_image8(__m512d dy, __m512d period, __m512d inv_period) {
  const __m512d round = _mm512_set1_pd(6755399441055744.0);
  const __m512d periods = _mm512_sub_pd(_mm512_fmadd_pd(dy, inv_period, round), round);
  return _mm512_fnmadd_pd(period, periods, dy);
}

template <bool kPeriodic>
void walk(const PairWalkArrays& a, std::size_t k0, std::size_t k1, ContactBatch& batch,
          PairFlush flush, void* context) {
  const PairReach* const reach = a.reach;
  std::uint8_t* const touching = a.touching;
  ContactHistory* const hist = a.springs;
  const __m512d period = _mm512_set1_pd(a.period), inv_period = _mm512_set1_pd(a.inv_period);
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  constexpr std::size_t kCapacity = ContactBatch::kCapacity;
  static_assert(ContactBatch::kSlack >= static_cast<int>(kLanes));
  std::size_t size = 0;
  for (std::size_t k = k0; k < k1; k += kLanes) {
    const std::size_t lanes = k1 - k < kLanes ? k1 - k : kLanes;
    const __mmask8 live = static_cast<__mmask8>((1u << lanes) - 1);
    __m512d xi, yi, zi, ri, xj, yj, zj, rj;
    load_reach(reach, a.first + k, lanes, xi, yi, zi, ri);
    load_reach(reach, a.partner + k, lanes, xj, yj, zj, rj);
    const __m512d dx = _mm512_sub_pd(xi, xj), dz = _mm512_sub_pd(zi, zj);
    __m512d dy = _mm512_sub_pd(yi, yj);
    if constexpr (kPeriodic) dy = nearest_image8(dy, period, inv_period);
    // spheres_touch, with its roundings.
    const __m512d rs = _mm512_add_pd(ri, rj);
    const __m512d d2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy)));
    const __mmask8 in = _mm512_mask_cmp_pd_mask(live, d2, _mm512_mul_pd(rs, rs), _CMP_LT_OQ);
    const __m128i flags = _mm_maskz_loadu_epi8(live, touching + k);
    const __mmask8 was = static_cast<__mmask8>(_mm_test_epi8_mask(flags, flags));
    if (in != was) [[unlikely]] {  // contacts made or broken
      for (unsigned changed = in ^ was; changed != 0; changed &= changed - 1) {
        const std::size_t s = k + static_cast<std::size_t>(__builtin_ctz(changed));
        const bool now = (in >> (s - k)) & 1u;
        touching[s] = now ? 1 : 0;
        if (!now) {
          hist[s] = ContactHistory{};
          share_record(a.share, a.share_offset[s]) = PairShare{};
        }
      }
    }
    // The touching lanes packed onto the batch's next rows: eight rows are stored, the spare
    // past kCapacity taking those beyond a full batch.
    const __m256i slots = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(k)), iota);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(batch.slot + size),
                        _mm256_maskz_compress_epi32(in, slots));
    _mm512_storeu_pd(batch.dx + size, _mm512_maskz_compress_pd(in, dx));
    _mm512_storeu_pd(batch.dy + size, _mm512_maskz_compress_pd(in, dy));
    _mm512_storeu_pd(batch.dz + size, _mm512_maskz_compress_pd(in, dz));
    // The flush reads the touching slots' springs: start the loads of the eight slots' records.
    for (std::size_t line = 0; line < kLanes * sizeof(ContactHistory); line += 64)
      __builtin_prefetch(reinterpret_cast<const char*>(hist + k) + line);
    size += static_cast<std::size_t>(__builtin_popcount(in));
    if (size >= kCapacity) {  // a full batch, as the portable walk's; the spare rows move up
      flush(context, batch, static_cast<int>(kCapacity));
      size -= kCapacity;
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(batch.slot),
                          _mm256_loadu_si256(reinterpret_cast<const __m256i*>(batch.slot + kCapacity)));
      _mm512_storeu_pd(batch.dx, _mm512_loadu_pd(batch.dx + kCapacity));
      _mm512_storeu_pd(batch.dy, _mm512_loadu_pd(batch.dy + kCapacity));
      _mm512_storeu_pd(batch.dz, _mm512_loadu_pd(batch.dz + kCapacity));
    }
  }
  flush(context, batch, static_cast<int>(size));
}

}  // namespace

void walk_pairs_avx512(const PairWalkArrays& a, std::size_t k0, std::size_t k1,
                       ContactBatch& batch, PairFlush flush, void* context) {
  if (a.periodic) {
    walk<true>(a, k0, k1, batch, flush, context);
  } else {
    walk<false>(a, k0, k1, batch, flush, context);
  }
}

}  // namespace repose::engine
