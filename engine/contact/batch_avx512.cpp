// resolve_batch's, resolve_slots' and resolve_wall_batch's loops for x86-64-v4 (AVX-512, eight
// lanes); built only on x86-64 and called only where the CPU has it (see batch.cpp).
#include <immintrin.h>

#include <algorithm>

#include "engine/contact/batch_kernels.hpp"
#include "engine/contact/batch_lanes.hpp"

namespace repose::engine {
namespace {

// Transposes the 8 x 8 doubles of rows a[0..7] in place: a[c] becomes column c.
inline void transpose8(__m512d (&a)[8]) {
  // Pairs of rows interleaved within 128-bit lanes (vshufpd: GCC 12's unpacklo/hi intrinsics
  // warn of an undefined operand, and a two-source permute there was 2 % slower), then pairs of
  // pairs and then halves by two-source permutes (vshuff64x2 there: 2 % slower, and it warns).
  __m512d t[8], u[8];
  for (int q = 0; q < 4; ++q) {
    t[2 * q] = _mm512_shuffle_pd(a[2 * q], a[2 * q + 1], 0x00);
    t[2 * q + 1] = _mm512_shuffle_pd(a[2 * q], a[2 * q + 1], 0xff);
  }
  const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  for (int q = 0; q < 2; ++q) {
    u[4 * q] = _mm512_permutex2var_pd(t[4 * q], lo, t[4 * q + 2]);
    u[4 * q + 1] = _mm512_permutex2var_pd(t[4 * q + 1], lo, t[4 * q + 3]);
    u[4 * q + 2] = _mm512_permutex2var_pd(t[4 * q], hi, t[4 * q + 2]);
    u[4 * q + 3] = _mm512_permutex2var_pd(t[4 * q + 1], hi, t[4 * q + 3]);
  }
  const __m512i first_halves = _mm512_setr_epi64(0, 1, 2, 3, 8, 9, 10, 11);
  const __m512i second_halves = _mm512_setr_epi64(4, 5, 6, 7, 12, 13, 14, 15);
  for (int q = 0; q < 4; ++q) {
    a[q] = _mm512_permutex2var_pd(u[q], first_halves, u[q + 4]);
    a[q + 4] = _mm512_permutex2var_pd(u[q], second_halves, u[q + 4]);
  }
}

constexpr __mmask8 kSpringDoubles = 0x3f;  // a ContactHistory: xi then xi_r, six doubles
static_assert(sizeof(ContactHistory) == 6 * sizeof(double));

// gather_slots_lanes eight rows at a time: each member's record and each slot's springs loaded
// whole, transposed into columns. Rows past size up to the next multiple of 8 get the last
// slot's inputs, as resolve_batch_lanes would give them.
inline void gather_slots_transposed(const PairSources& src, int size, ContactBatch& b) {
  for (int c0 = 0; c0 < size; c0 += 8) {
    const int last = std::min(8, size - c0) - 1;
    __m512d p[8], i[8], s[8];
    for (int l = 0; l < 8; ++l) {
      const std::uint32_t k = b.slot[c0 + std::min(l, last)];
      p[l] = _mm512_load_pd(&src.member[src.first[k]]);
      i[l] = _mm512_load_pd(&src.member[src.partner[k]]);
      s[l] = _mm512_maskz_loadu_pd(kSpringDoubles, &src.springs[k]);
    }
    transpose8(p), transpose8(i), transpose8(s);
    // p[0..2] v, p[3..5] w, p[6] r, p[7] m (PairMember's order); s[0..2] xi, s[3..5] xi_r.
    _mm512_storeu_pd(b.vx + c0, _mm512_sub_pd(p[0], i[0]));
    _mm512_storeu_pd(b.vy + c0, _mm512_sub_pd(p[1], i[1]));
    _mm512_storeu_pd(b.vz + c0, _mm512_sub_pd(p[2], i[2]));
    _mm512_storeu_pd(b.wpx + c0, p[3]), _mm512_storeu_pd(b.wpy + c0, p[4]);
    _mm512_storeu_pd(b.wpz + c0, p[5]);
    _mm512_storeu_pd(b.wix + c0, i[3]), _mm512_storeu_pd(b.wiy + c0, i[4]);
    _mm512_storeu_pd(b.wiz + c0, i[5]);
    _mm512_storeu_pd(b.rp + c0, p[6]), _mm512_storeu_pd(b.ri + c0, i[6]);
    _mm512_storeu_pd(b.mp + c0, p[7]), _mm512_storeu_pd(b.mi + c0, i[7]);
    _mm512_storeu_pd(b.sx + c0, s[0]), _mm512_storeu_pd(b.sy + c0, s[1]);
    _mm512_storeu_pd(b.sz + c0, s[2]);
    _mm512_storeu_pd(b.rx + c0, s[3]), _mm512_storeu_pd(b.ry + c0, s[4]);
    _mm512_storeu_pd(b.rz + c0, s[5]);
  }
  b.size = size;
}

// store_springs_lanes eight rows at a time: the spring columns transposed back into records.
inline void store_springs_transposed(const ContactBatch& b, ContactHistory* springs) {
  for (int c0 = 0; c0 < b.size; c0 += 8) {
    __m512d s[8] = {_mm512_loadu_pd(b.sx + c0), _mm512_loadu_pd(b.sy + c0),
                    _mm512_loadu_pd(b.sz + c0), _mm512_loadu_pd(b.rx + c0),
                    _mm512_loadu_pd(b.ry + c0), _mm512_loadu_pd(b.rz + c0),
                    _mm512_setzero_pd(),        _mm512_setzero_pd()};
    transpose8(s);
    const int lanes = std::min(8, b.size - c0);
    for (int l = 0; l < lanes; ++l)
      _mm512_mask_storeu_pd(&springs[b.slot[c0 + l]], kSpringDoubles, s[l]);
  }
}

}  // namespace

void resolve_batch_avx512(const ContactParams& p, double dt, ContactBatch& b) {
  resolve_batch_lanes(p, dt, b);
}

void resolve_slots_avx512(const ContactParams& p, double dt, const PairSources& src, int size,
                          ContactBatch& b) {
  gather_slots_transposed(src, size, b);
  resolve_batch_lanes(p, dt, b);
  store_springs_transposed(b, src.springs);
}

void resolve_wall_batch_avx512(const ContactParams& p, double dt, double omega, WallBatch& b) {
  resolve_wall_batch_lanes(p, dt, omega, b);
}

}  // namespace repose::engine
