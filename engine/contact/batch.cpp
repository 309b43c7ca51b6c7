#include "engine/contact/batch.hpp"

#include "engine/contact/batch_kernels.hpp"
#include "engine/contact/batch_lanes.hpp"

namespace repose::engine {

void resolve_batch_portable(const ContactParams& p, double dt, ContactBatch& b) {
  resolve_batch_lanes(p, dt, b);
}

void resolve_slots_portable(const ContactParams& p, double dt, const PairSources& src, int size,
                            ContactBatch& b) {
  gather_slots_lanes(src, size, b);
  resolve_batch_lanes(p, dt, b);
  store_springs_lanes(b, src.springs);
}

void resolve_wall_batch_portable(const ContactParams& p, double dt, double omega, WallBatch& b) {
  resolve_wall_batch_lanes(p, dt, omega, b);
}

bool avx512_kernel_available() {
#ifdef REPOSE_AVX512_KERNEL
  static const bool available = __builtin_cpu_supports("x86-64-v4");
  return available;
#else
  return false;
#endif
}

void resolve_batch(const ContactParams& p, double dt, ContactBatch& b) {
#ifdef REPOSE_AVX512_KERNEL
  if (avx512_kernel_available()) {
    resolve_batch_avx512(p, dt, b);
    return;
  }
#endif
  resolve_batch_portable(p, dt, b);
}

void resolve_slots(const ContactParams& p, double dt, const PairSources& src, int size,
                   ContactBatch& b) {
#ifdef REPOSE_AVX512_KERNEL
  if (avx512_kernel_available()) {
    resolve_slots_avx512(p, dt, src, size, b);
    return;
  }
#endif
  resolve_slots_portable(p, dt, src, size, b);
}

void resolve_wall_batch(const ContactParams& p, double dt, double omega, WallBatch& b) {
#ifdef REPOSE_AVX512_KERNEL
  if (avx512_kernel_available()) {
    resolve_wall_batch_avx512(p, dt, omega, b);
    return;
  }
#endif
  resolve_wall_batch_portable(p, dt, omega, b);
}

}  // namespace repose::engine
