#!/usr/bin/env bash
# Runs the README's first command the way a user does: ./deploy/run.sh (set up, build, serve),
# with extra arguments that must reach `repose serve` (a free port, a temporary database). Then
# health and a prediction must answer, and SIGTERM must stop the service with exit code 0.
# Usage: tests/deploy/run_command_test.sh   (from anywhere; exits non-zero on any failure)
set -euo pipefail
cd "$(dirname "$0")/../.."
tmp=$(mktemp -d)
log="$tmp/run.log"
pid=""
cleanup() {
  if [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null; then kill -9 "$pid" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() {
  echo "run-command test: FAIL: $*" >&2
  echo "--- ./deploy/run.sh output ---" >&2
  tail -30 "$log" >&2 || true
  exit 1
}

./deploy/run.sh --port 0 --db "$tmp/state/repose.db" >"$log" 2>&1 &
pid=$!
port=""
for _ in $(seq 1 600); do  # setup and an up-to-date build take seconds; a fresh build minutes
  port=$(sed -n 's#.*listening on http://127\.0\.0\.1:\([0-9]*\).*#\1#p' "$log" | head -1)
  [[ -n "$port" ]] && break
  kill -0 "$pid" 2>/dev/null || fail "./deploy/run.sh exited before the service listened"
  sleep 1
done
[[ -n "$port" ]] || fail "the service did not start listening within 600 s"
base="http://127.0.0.1:$port"

health=$(curl -sf "$base/v1/health") || fail "GET /v1/health did not answer 200"
grep -q '"status":"ok"' <<<"$health" || fail "health says: $health"
predict=$(curl -sf "$base/v1/predict?mu_s=0.8&mu_r=0.35&rpm=20") ||
  fail "GET /v1/predict did not answer 200"
python3 - "$predict" <<'PY' || fail "predict answered: $predict"
import json, sys
p = json.loads(sys.argv[1])
# The paper model (version 0) at mu_s 0.8, mu_r 0.35, 20 rpm: eq. 3 with Table 3's fit.
assert p["model_version"] == 0, p
assert 38.0 < p["aor_deg"] < 44.0, p
PY
[[ -f "$tmp/state/repose.db" ]] || fail "--db did not reach repose serve"

kill -TERM "$pid"
code=0
wait "$pid" || code=$?
pid=""
[[ $code -eq 0 ]] || fail "repose serve exited with $code after SIGTERM"
grep -q "stopped" "$log" || fail "no 'stopped' line after SIGTERM"
echo "run-command test: ok (port $port: health, predict, SIGTERM -> exit 0)"
