#!/usr/bin/env bash
# The AVX-512 members of the engine archive must define no external symbol besides their loops:
# an out-of-line contact law or helper compiled there could be picked by the linker for the
# portable code and crash CPUs without AVX-512. Usage: avx512_exports_check.sh path/to/librepose_engine.a
set -euo pipefail
symbols=$(nm -g --defined-only -A -C "$1" | grep -E '(batch|pair_walk)_avx512\.cpp\.o' || true)
loops='resolve_(wall_batch|batch|slots)_avx512|walk_pairs_avx512'
for loop in resolve_batch_avx512 resolve_slots_avx512 resolve_wall_batch_avx512 walk_pairs_avx512; do
  grep -q "$loop" <<<"$symbols" || { echo "no $loop in $1"; exit 1; }
done
extra=$(grep -Ev "$loops" <<<"$symbols" || true)
if [[ -n "$extra" ]]; then
  echo "an AVX-512 object exports more than its loops:"
  echo "$extra"
  exit 1
fi
echo "ok: the AVX-512 objects export only resolve_batch_avx512, resolve_slots_avx512, resolve_wall_batch_avx512 and walk_pairs_avx512"
