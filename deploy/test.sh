#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite with CTest and the README's run command, then the
# fast unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer (skip with
# REPOSE_SKIP_ASAN=1), and the server, queue, store and refit tests under ThreadSanitizer (skip
# with REPOSE_SKIP_TSAN=1). Ends with a table of each stage's seconds and test counts, and the
# compiler cache's hits, so that a slowdown shows in CI's log.
set -euo pipefail
cd "$(dirname "$0")/.."
logs=$(mktemp -d)
stages=()  # "stage|seconds|tests"
script_start=$(date +%s)

summary() {
  local rc=$?
  echo
  echo "test: stage                        seconds  tests"
  local row name secs tests
  for row in "${stages[@]}"; do
    IFS='|' read -r name secs tests <<<"$row"
    printf 'test: %-28s %7s  %s\n' "$name" "$secs" "$tests"
  done
  printf 'test: %-28s %7s  %s\n' "whole script" "$(( $(date +%s) - script_start ))" \
    "$([[ $rc -eq 0 ]] && echo ok || echo "FAILED (exit $rc)")"
  if command -v ccache >/dev/null; then
    echo "test: compiler cache (this run): $(ccache --print-stats |
      awk '$1=="direct_cache_hit"||$1=="preprocessed_cache_hit"{h+=$2}
           $1=="cache_miss"{m=$2} END{printf "%d hits, %d misses", h, m}')"
  fi
  rm -rf "$logs"
}
trap summary EXIT

# stage NAME COMMAND...: runs COMMAND and records its seconds.
stage() {
  local name=$1 start
  shift
  start=$(date +%s)
  "$@"
  stages+=("$name|$(( $(date +%s) - start ))|")
}

# tests NAME PRESET: runs one CTest preset and records its seconds and its pass count.
tests() {
  local name=$1 preset=$2 start log counts
  start=$(date +%s)
  log="$logs/$preset.log"
  ctest --preset "$preset" -j "$(nproc)" 2>&1 | tee "$log"
  counts=$(sed -n 's/^[0-9]*% tests passed, \([0-9]*\) tests failed out of \([0-9]*\)$/\2 run, \1 failed/p' "$log")
  stages+=("$name|$(( $(date +%s) - start ))|${counts:-none}")
}

stage "setup" ./deploy/setup.sh
command -v ccache >/dev/null && ccache --zero-stats >/dev/null
stage "release build" ./deploy/build.sh release
tests "release ctest" release
# The README's first command, run as a user runs it (build, start, health, predict, stop).
stage "README run command" tests/deploy/run_command_test.sh
if [[ "${REPOSE_SKIP_ASAN:-0}" != "1" ]]; then
  stage "ASan+UBSan build" ./deploy/build.sh asan --target unit_tests
  tests "ASan+UBSan ctest (unit)" asan
fi
if [[ "${REPOSE_SKIP_TSAN:-0}" != "1" ]]; then
  stage "TSan build" ./deploy/build.sh tsan --target service_unit_tests
  tests "TSan ctest" tsan
fi
