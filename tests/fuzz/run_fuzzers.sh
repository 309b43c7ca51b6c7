#!/usr/bin/env bash
# Runs libFuzzer targets built by the fuzz preset, each for a fixed time, and prints one line per
# target: how long it ran, executions, exec/s, coverage, and "clean" or the crash file.
# Before fuzzing, every input saved under tests/fuzz/crashes/<target>/ is replayed once (those are
# the regression inputs of crashes found earlier). Each run fuzzes a scratch copy of the seeds in
# tests/fuzz/corpus/<target>/ under --work-dir, so the repository's corpus is never written.
# Exit status: 0 when every target ran clean and every saved crash input passes, else 1.
#
# Usage: tests/fuzz/run_fuzzers.sh --bin-dir DIR --work-dir DIR [--seconds N] TARGET...
#   TARGET is a name without the fuzz_ prefix (http_request, spec_json, ...).
#   FUZZ_ARGS adds libFuzzer flags to every run (e.g. FUZZ_ARGS="-max_len=16384").
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bin_dir="" work_dir="" seconds=60 targets=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --bin-dir) bin_dir=$2; shift 2 ;;
    --work-dir) work_dir=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[[ -n $bin_dir && -n $work_dir && ${#targets[@]} -gt 0 ]] || { sed -n '10,12p' "$0" >&2; exit 2; }
[[ $seconds =~ ^[0-9]+$ && $seconds -gt 0 ]] || { echo "run_fuzzers: --seconds must be > 0" >&2; exit 2; }
mkdir -p "$work_dir"
work_dir=$(cd "$work_dir" && pwd)

# The router targets keep their SQLite store here; on tmpfs a commit costs no fsync.
scratch_parent=/dev/shm
[[ -d $scratch_parent && -w $scratch_parent ]] || scratch_parent=${TMPDIR:-/tmp}
REPOSE_FUZZ_TMPDIR=$(mktemp -d "$scratch_parent/repose-fuzz.XXXXXX")
export REPOSE_FUZZ_TMPDIR
trap 'rm -rf "$REPOSE_FUZZ_TMPDIR"' EXIT

failed=0
summary=()
for t in "${targets[@]}"; do
  exe="$bin_dir/fuzz_$t"
  [[ -x $exe ]] || { echo "run_fuzzers: $exe is not built" >&2; exit 2; }
  w="$work_dir/$t"
  rm -rf "$w"
  mkdir -p "$w/corpus" "$w/artifacts"
  if compgen -G "$here/corpus/$t/*" >/dev/null; then cp "$here/corpus/$t/"* "$w/corpus/"; fi
  dict=()
  [[ -f $here/dict/$t.dict ]] && dict=("-dict=$here/dict/$t.dict")

  # 1. The saved crash inputs, each run once.
  replay=""
  if compgen -G "$here/crashes/$t/*" >/dev/null; then
    known=("$here/crashes/$t/"*)
    still=0
    for f in "${known[@]}"; do
      if ! "$exe" -timeout=10 -rss_limit_mb=2048 "$f" >"$w/replay-$(basename "$f").log" 2>&1; then
        still=$((still + 1))
        echo "fuzz_$t: saved crash input still fails: $f (log $w/replay-$(basename "$f").log)"
      fi
    done
    replay="; ${#known[@]} saved crash inputs replayed, $still still fail"
    [[ $still -eq 0 ]] || failed=1
  fi

  # 2. Fuzz for the given time.
  echo "fuzz_$t: fuzzing for $seconds s (log $w/fuzz.log)"
  start=$(date +%s)
  rc=0
  # shellcheck disable=SC2086
  "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$w/artifacts/" "${dict[@]}" ${FUZZ_ARGS:-} "$w/corpus" >"$w/fuzz.log" 2>&1 ||
    rc=$?
  elapsed=$(($(date +%s) - start))
  log="$w/fuzz.log"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\).*/\1/p' <<<"$last")
  artifact=$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -1)
  if [[ $rc -eq 0 && -z $artifact ]]; then
    verdict="clean"
  else
    failed=1
    why=$(grep -m1 -E '==fuzz check failed==|ERROR: (AddressSanitizer|UndefinedBehaviorSanitizer|libFuzzer)|runtime error:|terminate called|SUMMARY:' "$log" |
          cut -c1-300 || true)
    verdict="CRASH (exit $rc) ${artifact:-no artifact}: ${why:-see $log}"
  fi
  line="fuzz_$t: ran ${elapsed} s, ${execs:-?} execs (${rate:-?}/s), cov ${cov:-?}, ft ${ft:-?}, corpus ${corp:-?}${replay}: $verdict"
  echo "$line"
  summary+=("$line")
done

echo
echo "== fuzz summary ($seconds s per target) =="
printf '%s\n' "${summary[@]}"
exit "$failed"
