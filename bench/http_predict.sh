#!/usr/bin/env bash
# Load test of GET /v1/predict with wrk on 64 and on 256 keep-alive connections, against the
# same JSON body served as a static file by nginx in the same run (the ceiling for this machine),
# nginx and repose alternately (ROUNDS times each), then repose again while a job runs on a
# worker. repose logs its line per request (to a file) and counts /metrics throughout. Prints
# requests/s and latency percentiles of each run and the ratios to nginx (issue 35's targets).
# Tools: deploy/setup.sh --bench (wrk, nginx-light). Needs a built `repose` (deploy/build.sh).
# Usage: bench/http_predict.sh [path/to/repose]
#   env: DURATION=10s CONNECTIONS="64 256" ROUNDS=2 THREADS=2
#        BASELINE=path/to/other/repose: that binary too, each of its runs after an nginx run of
#        its own (nginx, repose, nginx, baseline in every round), without the job part
set -euo pipefail
cd "$(dirname "$0")/.."
repose="${1:-${REPOSE_BIN:-./build/release/server/repose}}"
duration="${DURATION:-10s}"
connections="${CONNECTIONS:-64 256}"
rounds="${ROUNDS:-2}"
wrk_threads="${THREADS:-2}"
for tool in wrk nginx curl; do
  command -v "$tool" >/dev/null || { echo "bench: $tool missing; run deploy/setup.sh --bench" >&2; exit 1; }
done
[[ -x "$repose" ]] || { echo "bench: $repose not built; run deploy/build.sh release --target repose" >&2; exit 1; }

source bench/serve_process.sh
chmod 755 "$work"  # nginx workers run as an unprivileged user when started as root

free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }

# The service, logging one line per request to a file as in production.
start_serve repose "$repose" --threads-per-job "$(nproc)"
port=$port_repose
query="/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20"
curl -sf "http://127.0.0.1:$port$query" >"$work/predict.json"
if [[ -n "${BASELINE:-}" ]]; then
  start_serve baseline "$BASELINE"
  base_port=$port_baseline
  cmp -s <(curl -sf "http://127.0.0.1:$base_port$query") "$work/predict.json" ||
    { echo "bench: the baseline answers another body" >&2; exit 1; }
fi

# nginx serving the identical body as a static file (access log off: the ceiling).
nginx_port=$(free_port)
mkdir -p "$work/www/v1"
cp "$work/predict.json" "$work/www/v1/predict"
cat >"$work/nginx.conf" <<NGINX
worker_processes auto;
daemon off;
pid $work/nginx.pid;
error_log $work/nginx-error.log;
events { worker_connections 1024; }
http {
  access_log off;
  default_type application/json;
  client_body_temp_path $work/tmp; proxy_temp_path $work/tmp; fastcgi_temp_path $work/tmp;
  uwsgi_temp_path $work/tmp; scgi_temp_path $work/tmp;
  server { listen 127.0.0.1:$nginx_port; root $work/www; location / { try_files \$uri =404; } }
}
NGINX
mkdir -p "$work/tmp"
nginx -p "$work" -c "$work/nginx.conf" -e "$work/nginx-error.log" &
pids+=($!)
for _ in $(seq 100); do curl -sf "http://127.0.0.1:$nginx_port/v1/predict" >/dev/null && break; sleep 0.05; done
cmp -s <(curl -sf "http://127.0.0.1:$nginx_port/v1/predict") "$work/predict.json" ||
  { echo "bench: nginx does not serve the same body" >&2; exit 1; }

runs=0
run_wrk() {  # label connections url
  runs=$((runs + 1))
  local out="$work/run$runs.wrk"
  wrk -t"$wrk_threads" -c"$2" -d"$duration" --latency "$3" >"$out"
  local rps p50 p90 p99 errors
  rps=$(awk '/Requests\/sec/ {print $2}' "$out")
  p50=$(awk '$1=="50%" {print $2}' "$out")
  p90=$(awk '$1=="90%" {print $2}' "$out")
  p99=$(awk '$1=="99%" {print $2}' "$out")
  errors=$(awk '/Non-2xx|Socket errors/ {print}' "$out" | tr '\n' ' ')
  printf '%-26s c=%-4s %10s req/s   p50 %9s   p90 %9s   p99 %9s   %s\n' "$1" "$2" "$rps" "$p50" "$p90" "$p99" "$errors"
  echo "$1|$2|$rps|$p99" >>"$work/summary"
}

echo "bench: wrk -t$wrk_threads -d$duration on $(nproc) cores (load average $(cut -d' ' -f1-3 /proc/loadavg)); body $(wc -c <"$work/predict.json") bytes"
for c in $connections; do
  for _ in $(seq "$rounds"); do
    run_wrk "nginx static file" "$c" "http://127.0.0.1:$nginx_port/v1/predict"
    run_wrk "repose GET /v1/predict" "$c" "http://127.0.0.1:$port$query"
    if [[ -n "${BASELINE:-}" ]]; then
      run_wrk "nginx static file" "$c" "http://127.0.0.1:$nginx_port/v1/predict"
      run_wrk "baseline GET /v1/predict" "$c" "http://127.0.0.1:$base_port$query"
    fi
  done
done

# The same load with a quick-preset job running on the worker (on every core).
job=$(curl -sf -X POST "http://127.0.0.1:$port/v1/jobs" -H 'Content-Type: application/json' \
  -d '{"preset":"quick","mu_s":0.5,"mu_r":0.1,"rpm":20,"force":true}' |
  python3 -c 'import json,sys; print(json.load(sys.stdin)["id"])')
for _ in $(seq 600); do
  status=$(curl -sf "http://127.0.0.1:$port/v1/jobs/$job" | python3 -c 'import json,sys; print(json.load(sys.stdin)["status"])')
  [[ "$status" == "running" ]] && break
  sleep 0.1
done
sleep 1
for c in $connections; do
  run_wrk "nginx, job running" "$c" "http://127.0.0.1:$nginx_port/v1/predict"
  run_wrk "repose, job running" "$c" "http://127.0.0.1:$port$query"
done
status=$(curl -sf "http://127.0.0.1:$port/v1/jobs/$job" | python3 -c 'import json,sys; print(json.load(sys.stdin)["status"])')
echo "(the job was $status at the end of the runs)"
curl -sf -X DELETE "http://127.0.0.1:$port/v1/jobs/$job" >/dev/null || true
logged=$(grep -c 'http GET /v1/predict' "$work/repose.log" || true)
metric=$(curl -sf "http://127.0.0.1:$port/metrics" | grep 'repose_http_requests_total{method="GET",route="/v1/predict",status="200"}' | awk '{print $2}')
echo "log lines of GET /v1/predict: $logged; /metrics counts $metric"

python3 - "$work/summary" <<'PY'
import sys
def ms(v):
    for unit, f in (("us", 1e-3), ("ms", 1.0), ("s", 1e3)):
        if v.endswith(unit): return float(v[: -len(unit)]) * f
    return float(v)
rows = [l.strip().split("|") for l in open(sys.argv[1])]
# Each repose run against the nginx run just before it (same connections, same minute).
for i in range(1, len(rows)):
    label, c, rps, p99 = rows[i]
    if not label.startswith(("repose", "baseline")): continue
    n_label, n_c, n_rps, n_p99 = rows[i - 1]
    assert n_label.startswith("nginx") and n_c == c
    r = float(rps) / float(n_rps)
    print(f"{label:<26} c={c:<4} {100 * r:5.0f} % of nginx's requests/s (target >= 100 %), "
          f"p99 {ms(p99):.2f} ms vs nginx {ms(n_p99):.2f} ms = {ms(p99) / ms(n_p99):.2f} x (target < 1)")
PY
