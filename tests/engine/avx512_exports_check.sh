#!/usr/bin/env bash
# The AVX-512 member of the engine archive must define no external symbol besides its loops: an
# out-of-line contact law compiled there could be picked by the linker for the portable code and
# crash CPUs without AVX-512. Usage: avx512_exports_check.sh path/to/librepose_engine.a
set -euo pipefail
symbols=$(nm -g --defined-only -A -C "$1" | grep 'batch_avx512\.cpp\.o' || true)
loops='resolve_(wall_batch|batch|slots)_avx512'
grep -Eq "$loops" <<<"$symbols" || { echo "no AVX-512 loop in $1"; exit 1; }
extra=$(grep -Ev "$loops" <<<"$symbols" || true)
if [[ -n "$extra" ]]; then
  echo "the AVX-512 object exports more than its loops:"
  echo "$extra"
  exit 1
fi
echo "ok: the AVX-512 object exports only resolve_batch_avx512, resolve_slots_avx512 and resolve_wall_batch_avx512"
