#!/usr/bin/env bash
# Side-by-side DEM speed on the paper's drum: `repose bench --preset paper` against LIGGGHTS 3.8
# (Debian package) running the deck in ../shared/peer, at the same time step, on one thread/rank
# and on two, in the same run. Each engine runs REPEATS times per thread count, the two
# alternating, so that both see the same machine; prints every figure, the median of each and
# the ratio of the medians.
# Usage: bench/engine_vs_liggghts.sh [STEPS] [REPEATS]   (env REPOSE=path/to/repose, PEER=path/to/peer)
set -euo pipefail
cd "$(dirname "$0")/.."
steps="${1:-3000}"
repeats="${2:-3}"
repose="${REPOSE:-build/release/server/repose}"
peer="${PEER:-../shared/peer}"
dt="2.4455857e-05"  # the paper preset's step: 0.2 x Rayleigh time, 4089 steps per 0.1 s

if ! command -v liggghts >/dev/null; then
  echo "bench: installing liggghts and openmpi-bin (Debian)"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq liggghts openmpi-bin >/dev/null
fi
[[ -x "$repose" ]] || { echo "build first: ./deploy/build.sh release" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$peer/liggghts-drum.in" "$peer/liggghts-drum.data" "$work/"

liggghts_rate() {  # $1 = ranks
  local out loop atoms
  if [[ "$1" == 1 ]]; then
    out=$(cd "$work" && liggghts -in liggghts-drum.in -var nbench "$steps" -var dt "$dt" -log none)
  else
    out=$(cd "$work" && mpirun --allow-run-as-root -np "$1" --bind-to core liggghts \
          -in liggghts-drum.in -var nbench "$steps" -var dt "$dt" -log none)
  fi
  # "Loop time of T on P procs for S steps with N atoms[, finish time ...]"
  loop=$(printf '%s\n' "$out" | grep '^Loop time' | tail -n1 | awk '{print $4}')
  atoms=$(printf '%s\n' "$out" | grep '^Loop time' | tail -n1 | sed -E 's/.* with ([0-9]+) atoms.*/\1/')
  awk -v a="$atoms" -v s="$steps" -v t="$loop" 'BEGIN{printf "%.4g", a*s/t}'
}

repose_rate() {  # $1 = threads
  "$repose" bench --preset paper --steps "$steps" --threads "$1" --json 2>/dev/null |
    python3 -c 'import json,sys; j=json.load(sys.stdin); print("%.4g %d %.1f" % (j["particle_steps_per_s"], j["n_particles"], j["peak_rss_mb"]))'
}

median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END{print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }

echo "paper drum, $steps timed steps, dt = $dt s, $repeats alternating runs of each"
printf '%-8s %-22s %-22s %s\n' threads "repose [p-steps/s]" "LIGGGHTS [p-steps/s]" "ratio of medians"
for n in 1 2; do
  rs="" ls=""
  for ((k = 0; k < repeats; k++)); do
    read -r r np rss < <(repose_rate "$n")
    rs="$rs $r"
    ls="$ls $(liggghts_rate "$n")"
  done
  rm=$(echo "$rs" | median)
  lm=$(echo "$ls" | median)
  ratio=$(awk -v a="$rm" -v b="$lm" 'BEGIN{printf "%.2f", a/b}')
  printf '%-8s %-22s %-22s %s   (repose: %s particles, peak %s MB)\n' "$n" "$rm" "$lm" "$ratio" "$np" "$rss"
  echo "         runs: repose$rs; LIGGGHTS$ls"
done
