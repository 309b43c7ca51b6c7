# Sourced by the HTTP benches: a scratch folder ($work) removed at exit with every process in
# $pids, and start_serve, which starts a `repose serve` on a free port and waits until it listens.
work="$(mktemp -d)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

# start_serve NAME BINARY [serve args...]: sets port_NAME and pid_NAME; its log is $work/NAME.log.
start_serve() {
  local name=$1 binary=$2
  shift 2
  "$binary" serve --db "$work/$name.db" --host 127.0.0.1 --port 0 --workers 1 "$@" \
    2>"$work/$name.log" &
  local pid=$! port=""
  pids+=("$pid")
  for _ in $(seq 200); do
    port=$(sed -n 's/.*listening on http:\/\/127\.0\.0\.1:\([0-9]*\).*/\1/p' "$work/$name.log")
    [[ -n "$port" ]] && break
    sleep 0.05
  done
  [[ -n "$port" ]] || { echo "bench: $binary did not start" >&2; cat "$work/$name.log" >&2; exit 1; }
  printf -v "port_$name" '%s' "$port"
  printf -v "pid_$name" '%s' "$pid"
}
