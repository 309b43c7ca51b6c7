#!/usr/bin/env bash
# Fuzzes every parser the service exposes (HTTP request through the router, JSON spec, sweep
# body, results CSV, measurements CSV) with libFuzzer + ASan + UBSan, each for a fixed time, and
# prints one line per target: how long it ran, executions, exec/s, coverage (cov: of libFuzzer's
# last line), and "clean" or the crash file. Inputs saved under tests/fuzz/crashes/ are replayed
# first. Exits non-zero on any crash.
# Tools: deploy/setup.sh (Debian's clang with libFuzzer); builds the `fuzz` preset in
# build/fuzz (only the fuzz targets and the libraries they link).
# Usage: bench/fuzz.sh [SECONDS_PER_TARGET]   (default 60)
#   env: TARGETS="http_request spec_json ..." (default all), JOBS=2 (build parallelism),
#        FUZZ_ARGS (extra libFuzzer flags for every run)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
[[ $seconds =~ ^[0-9]+$ && $seconds -gt 0 ]] || { echo "usage: bench/fuzz.sh [SECONDS_PER_TARGET]" >&2; exit 2; }
read -r -a targets <<<"${TARGETS:-http_request spec_json sweep_body results_csv measurements_csv}"

./deploy/setup.sh
cmake --preset fuzz >/dev/null
build_targets=()
for t in "${targets[@]}"; do build_targets+=("fuzz_$t"); done
cmake --build --preset fuzz -j"${JOBS:-2}" --target "${build_targets[@]}"

exec tests/fuzz/run_fuzzers.sh --bin-dir build/fuzz/tests/fuzz --work-dir build/fuzz/tests/fuzz/run \
  --seconds "$seconds" "${targets[@]}"
