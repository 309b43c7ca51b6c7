#!/usr/bin/env python3
"""How the API answers during a big results import (issue 30, item 2).

    python3 bench/big_import.py [--binary build/release/server/repose] [--rows 100000]
                                [--diagnoses 3] [--json]

Starts `repose serve` on 127.0.0.1 (a free port, a fresh database in a temporary folder), imports
--rows rows into the `quick` preset and waits for the refit of those rows, then measures a second
import of --rows rows: the refit that follows covers twice --rows results. Meanwhile three
clients, each on its own keep-alive connection, ask GET /v1/health, GET /v1/jobs and
GET /v1/predict every 10 ms (an answer is timed from when its request was due, so a stall counts
in full), and --diagnoses clients each ask for a wide diagnosis (40 rows, 80 covariates) of a
stored dataset, one after another, as a load beside them. Printed: the import's
answer time, the write-lock hold and parse time the server logs for it, the refit's time, and
p50, p99 and the maximum answer time of each probed route from the import's start to the refit's
publication, beside the 100 ms anchor of issue 30. Exit status 0 when every probe answered 200.
Python 3 standard library only.
"""
import argparse
import http.client
import json
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time

ANCHOR_MS = 100.0
PROBES = {"health": "/v1/health", "jobs": "/v1/jobs",
          "predict": "/v1/predict?mu_s=0.5&mu_r=0.1&rpm=20&preset=quick"}


def rows_csv(n, seed):
    """n rows of about 9 bytes each (100 000 rows: 900 KB, as in issue 30): integer speeds,
    frictions and angles in range, the angle rising with both frictions."""
    rng = random.Random(seed)
    lines = ["rpm,mu_s,mu_r,aor_deg"]
    for _ in range(n):
        mu_s, mu_r = rng.randint(0, 9), rng.randint(0, 9)
        aor = 20 + 2 * mu_s + mu_r + rng.randint(0, 9)
        lines.append(f"{rng.randint(1, 9)},{mu_s},{mu_r},{aor}")
    return ("\n".join(lines) + "\n").encode()


def wide_csv(rows, covariates, seed):
    rng = random.Random(seed)
    names = [f"c{k}" for k in range(covariates)]
    lines = [",".join(["rpm", "mu_s", "mu_r", "aor_deg", *names])]
    for _ in range(rows):
        values = [f"{rng.uniform(5, 30):.2f}", "0.5", "0.1", f"{rng.uniform(25, 45):.2f}"]
        lines.append(",".join(values + [f"{rng.gauss(0, 1):.3f}" for _ in names]))
    return ("\n".join(lines) + "\n").encode()


class Server:
    def __init__(self, binary, folder):
        self.log_path = os.path.join(folder, "server.log")
        self.log_file = open(self.log_path, "wb")
        self.proc = subprocess.Popen(
            [binary, "serve", "--db", os.path.join(folder, "repose.db"), "--host", "127.0.0.1",
             "--port", "0", "--workers", "1", "--threads-per-job", "1"],
            stdin=subprocess.DEVNULL, stdout=self.log_file, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            m = re.search(r"listening on http://127\.0\.0\.1:(\d+)", self.log())
            if m:
                self.port = int(m[1])
                return
            if self.proc.poll() is not None:
                break
            time.sleep(0.05)
        raise SystemExit(f"repose serve did not start:\n{self.log()[-2000:]}")

    def log(self):
        with open(self.log_path, "rb") as f:
            return f.read().decode("utf-8", "replace")

    def request(self, method, target, body=None, ctype=None, timeout=600):
        conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=timeout)
        try:
            headers = {"Content-Type": ctype} if ctype else {}
            conn.request(method, target, body=body, headers=headers)
            r = conn.getresponse()
            return r.status, r.read()
        finally:
            conn.close()

    def model_n(self):
        status, body = self.request("GET", "/v1/model?preset=quick")
        return json.loads(body).get("n", 0) if status == 200 else 0

    def stop(self):
        self.proc.send_signal(signal.SIGTERM)
        try:
            self.proc.wait(30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
        self.log_file.close()


def import_rows(server, body):
    t0 = time.monotonic()
    status, answer = server.request("POST", "/v1/results/import?preset=quick&source=bench", body,
                                    "text/csv")
    if status != 200:
        raise SystemExit(f"import answered {status}: {answer[:300]!r}")
    return time.monotonic() - t0


def wait_model(server, n, timeout=600):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if server.model_n() == n:
            return time.monotonic()
        time.sleep(0.05)
    raise SystemExit(f"no model fitted to {n} results within {timeout} s")


def probe(port, target, stop, out, interval=0.01):
    """Asks target every `interval` s on one keep-alive connection and records (status, seconds)
    per answer, timed from when the request was due: a stalled answer delays the next ones, and
    they count as late too (no coordinated omission)."""
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    due = time.monotonic()
    while not stop.is_set():
        time.sleep(max(0.0, due - time.monotonic()))
        try:
            conn.request("GET", target)
            r = conn.getresponse()
            r.read()
            out.append((r.status, time.monotonic() - due))
        except (OSError, http.client.HTTPException):
            out.append((0, time.monotonic() - due))
            conn.close()
            conn = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
        due += interval
    conn.close()


def diagnose(server, stop, out):
    while not stop.is_set():
        t0 = time.monotonic()
        status, _ = server.request("GET", "/v1/diagnosis?dataset=wide")
        out.append((status, time.monotonic() - t0))


def percentile(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(q * len(values)))] if values else float("nan")


def refit_text(refit):
    if not refit:
        return "no refit line"
    return f"{refit[0]} ms (read {refit[1]}, fit {refit[2]}, store {refit[3]})"


def last_log(server, pattern):
    found = re.findall(pattern, server.log())
    return found[-1] if found else None


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--binary", default="build/release/server/repose")
    p.add_argument("--rows", type=int, default=100000, help="rows of each import")
    p.add_argument("--diagnoses", type=int, default=3, help="wide diagnoses asked at once")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    args = p.parse_args()
    with tempfile.TemporaryDirectory(prefix="repose-big-import-") as folder:
        server = Server(os.path.abspath(args.binary), folder)
        try:
            return run(server, args)
        finally:
            server.stop()


def run(server, args):
    first, second = rows_csv(args.rows, 1), rows_csv(args.rows, 2)
    import_rows(server, first)
    wait_model(server, args.rows)
    if args.diagnoses:
        status, answer = server.request("POST", "/v1/measurements?name=wide",
                                        wide_csv(40, 80, 3), "text/csv")
        if status != 201:
            raise SystemExit(f"storing the wide dataset answered {status}: {answer[:300]!r}")

    stop, load_stop = threading.Event(), threading.Event()
    samples = {name: [] for name in PROBES}
    diagnoses = []
    threads = [threading.Thread(target=probe, args=(server.port, target, stop, samples[name]))
               for name, target in PROBES.items()]
    threads += [threading.Thread(target=diagnose, args=(server, load_stop, diagnoses))
                for _ in range(args.diagnoses)]
    for t in threads:
        t.start()
    time.sleep(0.5)
    for got in samples.values():
        got.clear()
    t0 = time.monotonic()
    import_s = import_rows(server, second)
    published = wait_model(server, 2 * args.rows)
    stop.set()
    load_stop.set()
    for t in threads:
        t.join()

    stored = last_log(server, r"import quick: (\d+) rows parsed in ([\d.]+) ms, stored in "
                              r"([\d.]+) ms")
    refit = last_log(server, r"refit quick: version \d+ from %d results, chi2/dof \S+, (\d+) ms "
                             r"\(read (\d+), fit (\d+), store (\d+)\)" % (2 * args.rows))
    report = {
        "rows": args.rows, "body_bytes": len(second), "import_s": round(import_s, 3),
        "parse_ms": float(stored[1]) if stored else None,
        "store_ms (write lock held)": float(stored[2]) if stored else None,
        "refit_s (import answered to model published)": round(published - t0 - import_s, 3),
        "refit ms (server log: all, read, fit, store)": [int(v) for v in refit] if refit else None,
        "diagnoses answered": [s for s, _ in diagnoses],
        "routes": {},
    }
    failed = False
    for name, got in samples.items():
        ms = [s * 1e3 for _, s in got]
        bad = sum(1 for status, _ in got if status != 200)
        failed |= bad > 0 or not got
        report["routes"][name] = {"answers": len(got), "not_200": bad,
                                  "p50_ms": round(percentile(ms, 0.5), 1),
                                  "p99_ms": round(percentile(ms, 0.99), 1),
                                  "max_ms": round(max(ms, default=float("nan")), 1)}
    if args.json:
        print(json.dumps(report, indent=1))
        return 1 if failed else 0
    print(f"import of {args.rows} rows ({len(second)} B) answered in {import_s:.2f} s; "
          f"parse {report['parse_ms']} ms, store (write lock held) "
          f"{report['store_ms (write lock held)']} ms")
    print(f"refit over {2 * args.rows} results: published "
          f"{report['refit_s (import answered to model published)']:.2f} s after the import's "
          f"answer; server log: {refit_text(refit)}")
    if args.diagnoses:
        print(f"{args.diagnoses} wide diagnoses at once, answered: {report['diagnoses answered']}")
    print(f"{'route':8} {'answers':>7} {'not 200':>7} {'p50 ms':>8} {'p99 ms':>8} {'max ms':>8}"
          f"  p99 vs {ANCHOR_MS:.0f} ms")
    for name, r in report["routes"].items():
        verdict = "within" if r["p99_ms"] <= ANCHOR_MS else "OVER"
        print(f"{name:8} {r['answers']:7} {r['not_200']:7} {r['p50_ms']:8} {r['p99_ms']:8} "
              f"{r['max_ms']:8}  {verdict}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
