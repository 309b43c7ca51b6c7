#!/usr/bin/env python3
"""Wide diagnoses against the real `repose serve` (issue 30, item 3), three measurements:

  1. wide:    GET /v1/diagnosis of 40 rows with 80 covariates (status, seconds, answer bytes);
  2. hang-up: --clients clients ask for a medium diagnosis (200 rows, 20 covariates, under the
              cost limit) and close their connection after 0.3 s; then a cheap diagnosis (10
              rows, 1 covariate) is timed: it waits for whatever work of the gone clients still
              holds the compute threads;
  3. sigterm: --queued clients ask for the medium diagnosis and wait; 0.5 s later SIGTERM, and
              the seconds until the process exits, with the answers the clients got.

    python3 bench/wide_diagnosis.py [--binary build/release/server/repose] [--io-threads 2]

The server runs with --io-threads 2 (2 compute threads) in a temporary folder. Standard library
only; prints one line per measurement.
"""
import argparse
import http.client
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "hostile"))
from issue_requests import diagnosis_csv  # noqa: E402  (the one generator of wide datasets)


def dataset_csv(rows, covariates, seed=1):
    """AoR rising with rpm and with the first three covariates, plus noise of sd 0.3 deg: the
    hostile test's wide dataset (tests/hostile/issue_requests.py), as text."""
    return diagnosis_csv(rows, covariates, seed).decode()


class Server:
    def __init__(self, binary, folder, io_threads):
        self.log_path = os.path.join(folder, "serve.log")
        self.log = open(self.log_path, "wb")
        self.proc = subprocess.Popen(
            [binary, "serve", "--db", os.path.join(folder, "repose.db"), "--port", "0",
             "--workers", "1", "--threads-per-job", "1", "--io-threads", str(io_threads)],
            stdout=self.log, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            m = re.search(r"listening on http://127\.0\.0\.1:(\d+)", self.text())
            if m:
                self.port = int(m[1])
                return
            time.sleep(0.05)
        sys.exit("the server did not start:\n" + self.text()[-2000:])

    def text(self):
        with open(self.log_path, "rb") as f:
            return f.read().decode("utf-8", "replace")

    def request(self, method, target, body=None, ctype=None, timeout=120):
        conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=timeout)
        conn.request(method, target, body, {"Content-Type": ctype} if ctype else {})
        r = conn.getresponse()
        data = r.read()
        conn.close()
        return r.status, data

    def store(self, name, rows, covariates):
        status, body = self.request("POST", f"/v1/measurements?name={name}",
                                    dataset_csv(rows, covariates), "text/csv")
        if status != 201:
            sys.exit(f"storing {name}: {status} {body[:200]!r}")


def send_raw(port, target):
    """A connection with a GET sent and nothing read yet."""
    s = socket.create_connection(("127.0.0.1", port))
    s.sendall(f"GET {target} HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n".encode())
    return s


def wide(server):
    t = time.monotonic()
    status, body = server.request("GET", "/v1/diagnosis?dataset=wide")
    print(f"wide (40 rows, 80 covariates): {status} in {time.monotonic() - t:.2f} s, "
          f"{len(body)} B: {body[:160]!r}")


def hang_up(server, clients):
    socks = [send_raw(server.port, "/v1/diagnosis?dataset=medium") for _ in range(clients)]
    time.sleep(0.3)
    for s in socks:
        s.close()
    t = time.monotonic()
    status, _ = server.request("GET", "/v1/diagnosis?dataset=cheap")
    print(f"hang-up: {clients} clients gone after 0.3 s; the cheap diagnosis then answered "
          f"{status} in {time.monotonic() - t:.2f} s")


def sigterm(server, queued):
    answers = []

    def client():
        try:
            status, _ = server.request("GET", "/v1/diagnosis?dataset=medium")
            answers.append(status)
        except (OSError, http.client.HTTPException) as e:
            answers.append(type(e).__name__)

    threads = [threading.Thread(target=client) for _ in range(queued)]
    for th in threads:
        th.start()
    time.sleep(0.5)
    t = time.monotonic()
    server.proc.send_signal(signal.SIGTERM)
    code = server.proc.wait(120)
    took = time.monotonic() - t
    for th in threads:
        th.join()
    counts = {a: answers.count(a) for a in sorted(set(answers), key=str)}
    print(f"sigterm with {queued} medium diagnoses asked: exit {code} {took:.2f} s after the "
          f"signal; answers {counts}")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--binary", default="build/release/server/repose")
    p.add_argument("--io-threads", type=int, default=2)
    p.add_argument("--clients", type=int, default=3, help="clients that hang up")
    p.add_argument("--queued", type=int, default=10, help="diagnoses asked before SIGTERM")
    args = p.parse_args()
    with tempfile.TemporaryDirectory(prefix="repose-wide-") as folder:
        server = Server(os.path.abspath(args.binary), folder, args.io_threads)
        try:
            server.store("wide", 40, 80)
            server.store("medium", 200, 20)
            server.store("cheap", 10, 1)
            t = time.monotonic()
            server.request("GET", "/v1/diagnosis?dataset=medium")
            print(f"medium (200 rows, 20 covariates) alone: {time.monotonic() - t:.2f} s")
            wide(server)
            hang_up(server, args.clients)
            sigterm(server, args.queued)
        finally:
            if server.proc.poll() is None:
                server.proc.kill()


if __name__ == "__main__":
    main()
