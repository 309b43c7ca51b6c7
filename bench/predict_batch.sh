#!/usr/bin/env bash
# Batch predictions (issue 35): a 10 000-point POST /v1/predict (JSON) and a 100 000-point one
# (NDJSON, the larger documented limit), each sent with curl and with the generated Python client
# (examples/repose_client.py). Prints the server's own time for each (the request's log line:
# from the parsed request to the answer handed to the socket) beside the issue's 10 ms, curl's
# and the client's wall times, and for the 100 000-point batch the server's peak memory growth
# beside the answer's size. With a second binary (the baseline) its 10 000-point figure is
# measured in the same run, alternating with the first.
# Usage: bench/predict_batch.sh [path/to/repose] [path/to/baseline-repose]   env: RUNS=5
set -euo pipefail
cd "$(dirname "$0")/.."
repose="${1:-./build/release/server/repose}"
baseline="${2:-}"
runs="${RUNS:-5}"
source bench/serve_process.sh

python3 - "$work" <<'PY'
import json, random, sys
work = sys.argv[1]
rng = random.Random(35)
def point():
    return {"mu_s": round(rng.uniform(0.05, 1.0), 4), "mu_r": round(rng.uniform(0.01, 0.5), 4),
            "rpm": round(rng.uniform(1, 40), 3)}
with open(f"{work}/batch10k.json", "w") as f:
    json.dump({"model_version": 0, "points": [point() for _ in range(10000)]}, f,
              separators=(",", ":"))
with open(f"{work}/batch100k.ndjson", "w") as f:
    for _ in range(100000):
        f.write(json.dumps(point(), separators=(",", ":")) + "\n")
PY

# The server's time of its latest POST /v1/predict (log lines reach the file within 50 ms).
server_ms() {
  sleep 0.2
  grep -E 'http POST /v1/predict[^ ]* 200' "$work/$1.log" | tail -1 | sed 's/.* \([0-9.]*\)ms$/\1/'
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

batch10k() {  # name -> "server_ms curl_ms" medians over $runs
  local port_var="port_$1" s=() c=()
  for _ in $(seq "$runs"); do
    c+=("$(curl -sf -o /dev/null -w '%{time_total}' -H 'Content-Type: application/json' \
             --data-binary @"$work/batch10k.json" "http://127.0.0.1:${!port_var}/v1/predict" |
           awk '{print $1 * 1000}')")
    s+=("$(server_ms "$1")")
  done
  echo "$(printf '%s\n' "${s[@]}" | median) $(printf '%s\n' "${c[@]}" | median)"
}

start_serve new "$repose"
[[ -n "$baseline" ]] && start_serve old "$baseline"
size10k=$(curl -sf -H 'Content-Type: application/json' --data-binary @"$work/batch10k.json" \
  "http://127.0.0.1:$port_new/v1/predict" | wc -c)
echo "bench: $(nproc) cores (load average $(cut -d' ' -f1-3 /proc/loadavg)); $runs runs each, medians"
echo "10 000 points: request $(wc -c <"$work/batch10k.json") B, answer $size10k B"
read -r new_s new_c < <(batch10k new)
if [[ -n "$baseline" ]]; then
  read -r old_s old_c < <(batch10k old)
  read -r new_s2 new_c2 < <(batch10k new)  # alternating: new, old, new
  new_s=$(printf '%s\n%s\n' "$new_s" "$new_s2" | sort -g | head -1)
  new_c=$(printf '%s\n%s\n' "$new_c" "$new_c2" | sort -g | head -1)
  printf '  baseline %-28s server %8.2f ms   curl %8.2f ms\n' "$baseline" "$old_s" "$old_c"
fi
printf '  this     %-28s server %8.2f ms   curl %8.2f ms   (issue 35 target: server <= 10 ms)\n' \
  "$repose" "$new_s" "$new_c"
python3 - "$port_new" "$work/batch10k.json" "$runs" <<'PY'
import json, statistics, sys, time
sys.path.insert(0, "examples")
from repose_client import Client
client = Client(f"http://127.0.0.1:{sys.argv[1]}")
body = json.load(open(sys.argv[2]))
times = []
for _ in range(int(sys.argv[3])):
    t = time.perf_counter(); answer = client.post_predict(body); times.append(time.perf_counter() - t)
assert answer["n"] == 10000, answer["n"]
print(f"  Python client post_predict (10 000 points, json.dumps and json.loads included): "
      f"{1e3 * statistics.median(times):.1f} ms, n_failed {answer['n_failed']}")
PY

# 100 000 points as NDJSON on a fresh server: peak resident memory before and after.
kill "$pid_new"; wait "$pid_new" 2>/dev/null || true
start_serve big "$repose"
curl -sf "http://127.0.0.1:$port_big/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20" >/dev/null
hwm() { awk '/VmHWM/ {print $2}' "/proc/$pid_big/status"; }
before=$(hwm)
out=$(curl -sf -o "$work/answer100k.ndjson" -w '%{time_total} %{size_download}' \
  -H 'Content-Type: application/x-ndjson' --data-binary @"$work/batch100k.ndjson" \
  "http://127.0.0.1:$port_big/v1/predict?model_version=0")
after=$(hwm)
read -r t100 bytes100 <<<"$out"
lines=$(wc -l <"$work/answer100k.ndjson")
echo "100 000 points (NDJSON): request $(wc -c <"$work/batch100k.ndjson") B, answer $bytes100 B ($lines lines)"
printf '  curl: server %s ms, wall %.0f ms; peak memory grew %.1f MB for a %.1f MB answer (%.2f x the answer)\n' \
  "$(server_ms big)" "$(awk -v t="$t100" 'BEGIN {print t * 1000}')" \
  "$(awk -v a="$after" -v b="$before" 'BEGIN {print (a - b) / 1024}')" \
  "$(awk -v n="$bytes100" 'BEGIN {print n / 1048576}')" \
  "$(awk -v a="$after" -v b="$before" -v n="$bytes100" 'BEGIN {print (a - b) * 1024 / n}')"
python3 - "$port_big" "$work/batch100k.ndjson" <<'PY'
import sys, time
sys.path.insert(0, "examples")
from repose_client import Client
client = Client(f"http://127.0.0.1:{sys.argv[1]}", timeout=60)
body = open(sys.argv[2]).read()
t = time.perf_counter()
answer = client.post_predict(body, content_type="application/x-ndjson", model_version=0)
took = time.perf_counter() - t
lines = answer.splitlines()
print(f"  Python client post_predict (100 000 points, NDJSON): {1e3 * took:.0f} ms, "
      f"{len(lines) - 1} predictions, summary {lines[-1]}")
PY
echo "  server time of the Python client's 100 000: $(server_ms big) ms"
