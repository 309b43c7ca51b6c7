#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite with CTest and the README's run command, then the
# fast unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer (skip with
# REPOSE_SKIP_ASAN=1), and the concurrent tests (the server, queue, store and refit) under
# ThreadSanitizer (skip with REPOSE_SKIP_TSAN=1). The two sanitizer builds compile at nice 19
# beside the tests before them: those tests leave about a third of the cores idle (they wait on
# servers, Slurm and sockets), and at nice 19 a build takes only what the tests leave. Ends with a
# table of each stage's seconds and test counts, and the compiler cache's hits, so that a slowdown
# shows in CI's log.
set -euo pipefail
cd "$(dirname "$0")/.."
logs=$(mktemp -d)
stages=()  # "stage|seconds|tests"
builds_pid=""  # the process group of the background sanitizer builds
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
  [[ -n "$builds_pid" ]] && kill -- "-$builds_pid" 2>/dev/null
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

# shard_counts DIR: "TESTS PROCESSES" summed over the GoogleTest shards' reports in DIR
# (the sanitizer builds run each test program as a few shard processes; tests/CMakeLists.txt).
shard_counts() {
  python3 - "$1" <<'PY'
import json, pathlib, sys
reports = [json.loads(p.read_text()) for p in pathlib.Path(sys.argv[1]).glob("*.json")]
print(sum(r["tests"] for r in reports), len(reports))
PY
}

# tests NAME PRESET: runs one CTest preset and records its seconds and its pass count (with the
# sanitizers' shards counted as the GoogleTest tests they ran).
tests() {
  local name=$1 preset=$2 start log counts reports ran failed tests procs
  start=$(date +%s)
  log="$logs/$preset.log"
  reports="build/$preset/gtest-reports"
  rm -rf "$reports"
  ctest --preset "$preset" -j "$(nproc)" 2>&1 | tee "$log"
  counts=$(sed -n 's/^[0-9]*% tests passed, \([0-9]*\) tests failed out of \([0-9]*\)$/\2 run, \1 failed/p' "$log")
  if [[ -n "$counts" && -d "$reports" ]]; then
    read -r ran _ failed _ <<<"$counts"
    read -r tests procs < <(shard_counts "$reports")
    counts="$(( ran - procs + tests )) run ($tests of them in $procs GoogleTest shard processes), $failed failed"
  fi
  stages+=("$name|$(( $(date +%s) - start ))|${counts:-none}")
}

# sanitizer_build PRESET TARGET: builds TARGET of PRESET at nice 19, its output to a log, its
# seconds and exit status to files (run in the background, awaited by await_build).
sanitizer_build() {
  local preset=$1 target=$2 start rc=0
  start=$(date +%s)
  nice -n 19 ./deploy/build.sh "$preset" --target "$target" >"$logs/$preset-build.log" 2>&1 || rc=$?
  echo "$(( $(date +%s) - start ))" >"$logs/$preset-build.secs"
  echo "$rc" >"$logs/$preset-build.rc"
}

# await_build NAME PRESET: waits for the background build of PRESET, prints its log and records
# its seconds (and how many of them the script waited after the stages beside it); stops the
# script when it failed.
await_build() {
  local name=$1 preset=$2 start
  start=$(date +%s)
  while [[ ! -f "$logs/$preset-build.rc" ]]; do sleep 1; done
  cat "$logs/$preset-build.log"
  stages+=("$name|$(cat "$logs/$preset-build.secs")|(waited $(( $(date +%s) - start )) s after the tests beside it)")
  [[ "$(cat "$logs/$preset-build.rc")" == 0 ]] || { echo "test: $name failed" >&2; exit 1; }
}

stage "setup" ./deploy/setup.sh
command -v ccache >/dev/null && ccache --zero-stats >/dev/null
stage "release build" ./deploy/build.sh release
if [[ "${REPOSE_SKIP_ASAN:-0}" != "1" || "${REPOSE_SKIP_TSAN:-0}" != "1" ]]; then
  set -m  # the builds get a process group of their own, which the exit trap stops
  {
    [[ "${REPOSE_SKIP_ASAN:-0}" == "1" ]] || sanitizer_build asan unit_tests
    [[ "${REPOSE_SKIP_TSAN:-0}" == "1" ]] || sanitizer_build tsan concurrency_tests
  } &
  builds_pid=$!
  set +m
fi
tests "release ctest" release
# The README's first command, run as a user runs it (build, start, health, predict, stop).
stage "README run command" tests/deploy/run_command_test.sh
if [[ "${REPOSE_SKIP_ASAN:-0}" != "1" ]]; then
  await_build "ASan+UBSan build" asan
  tests "ASan+UBSan ctest (unit)" asan
fi
if [[ "${REPOSE_SKIP_TSAN:-0}" != "1" ]]; then
  await_build "TSan build" tsan
  tests "TSan ctest" tsan
fi
builds_pid=""
