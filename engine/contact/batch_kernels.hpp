// The instruction-set variants behind resolve_batch and resolve_wall_batch
// (engine/contact/batch.hpp), exposed so that tests can check they agree bit for bit. Both pick
// one once per process; thread-safe.
#pragma once

#include "engine/contact/batch.hpp"

namespace repose::engine {

// The loop compiled for the build's -march (REPOSE_ARCH).
void resolve_batch_portable(const ContactParams& p, double dt, ContactBatch& b);
void resolve_slots_portable(const ContactParams& p, double dt, const PairSources& src, int size,
                            ContactBatch& b);
void resolve_wall_batch_portable(const ContactParams& p, double dt, double omega, WallBatch& b);
// True when this build has the x86-64-v4 (AVX-512) loop and this CPU can run it.
bool avx512_kernel_available();
#ifdef REPOSE_AVX512_KERNEL
// The loop compiled for x86-64-v4; call only when avx512_kernel_available().
void resolve_batch_avx512(const ContactParams& p, double dt, ContactBatch& b);
// Its gather loads each member's record and each slot's springs whole and transposes them in
// registers, eight slots at a time.
void resolve_slots_avx512(const ContactParams& p, double dt, const PairSources& src, int size,
                          ContactBatch& b);
void resolve_wall_batch_avx512(const ContactParams& p, double dt, double omega, WallBatch& b);
#endif

}  // namespace repose::engine
