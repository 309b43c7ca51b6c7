// resolve_batch's and resolve_wall_batch's loops for x86-64-v4 (AVX-512, eight lanes); built only
// on x86-64 and called only where the CPU has it (see batch.cpp).
#include "engine/contact/batch_kernels.hpp"
#include "engine/contact/batch_lanes.hpp"

namespace repose::engine {

void resolve_batch_avx512(const ContactParams& p, double dt, ContactBatch& b) {
  resolve_batch_lanes(p, dt, b);
}

void resolve_wall_batch_avx512(const ContactParams& p, double dt, double omega, WallBatch& b) {
  resolve_wall_batch_lanes(p, dt, omega, b);
}

}  // namespace repose::engine
