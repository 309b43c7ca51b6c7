#!/usr/bin/env python3
"""SIGTERM while clients open a new connection for every request (issue 30, item 7).

    python3 bench/sigterm_new_connections.py [BINARY] [--runs 8] [--clients 24] [--load-s 2]

Each run starts `BINARY serve` on a fresh database, lets --clients threads each send
`GET /v1/health` with `Connection: close` on a new connection, over and over, for --load-s
seconds, then sends SIGTERM. A request counts as sent before the signal when `sendall` returned
before it; each such request must get its whole answer. Prints, per run, the requests sent before
the signal and those that got no answer (with how long before the signal they were sent and
what the client saw), then the totals. Exit status 1 when any was lost. Standard library only.
The drill in bench/drills.py sends on keep-alive connections, which never met this window.
"""
import argparse
import re
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

REQUEST = b"GET /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n"


def start(binary, folder):
    log = Path(folder) / "serve.log"
    proc = subprocess.Popen([binary, "serve", "--db", f"{folder}/repose.db", "--port", "0",
                             "--workers", "1"], stdout=open(log, "w"), stderr=subprocess.STDOUT)
    for _ in range(300):
        found = re.findall(r"listening on http://127\.0\.0\.1:(\d+)", log.read_text())
        if found:
            return proc, int(found[-1])
        time.sleep(0.1)
    sys.exit("the server did not start: " + log.read_text())


def client(port, stop, records):
    """Sends REQUEST on new connections until `stop`; records (sent_at, answered, what)."""
    while not stop.is_set():
        try:
            s = socket.create_connection(("127.0.0.1", port), timeout=5)
        except OSError:
            continue  # refused once the listener has closed: never sent
        with s:
            try:
                s.sendall(REQUEST)
                sent = time.monotonic()
            except OSError:
                continue
            data = b""
            try:
                while chunk := s.recv(65536):
                    data += chunk
                whole = data.startswith(b"HTTP/1.1 200") and data.rstrip().endswith(b"}")
                records.append((sent, whole, "an answer" if whole else f"{len(data)} bytes"))
            except OSError as e:
                records.append((sent, False, type(e).__name__))


def one_run(binary, clients, load_s):
    with tempfile.TemporaryDirectory() as folder:
        proc, port = start(binary, folder)
        stop, records = threading.Event(), []
        threads = [threading.Thread(target=client, args=(port, stop, records))
                   for _ in range(clients)]
        for t in threads:
            t.start()
        time.sleep(load_s)
        signalled = time.monotonic()
        proc.send_signal(signal.SIGTERM)
        code = proc.wait(30)
        stop.set()
        for t in threads:
            t.join()
    before = [r for r in records if r[0] < signalled]
    lost = [(round((signalled - r[0]) * 1e3, 2), r[2]) for r in before if not r[1]]
    return len(before), lost, code


def main():
    p = argparse.ArgumentParser()
    p.add_argument("binary", nargs="?", default="build/release/server/repose")
    p.add_argument("--runs", type=int, default=8)
    p.add_argument("--clients", type=int, default=24)
    p.add_argument("--load-s", type=float, default=2.0)
    args = p.parse_args()
    sent_total, lost_total = 0, 0
    for run in range(args.runs):
        sent, lost, code = one_run(args.binary, args.clients, args.load_s)
        sent_total += sent
        lost_total += len(lost)
        print(f"run {run + 1}: {sent} requests sent before SIGTERM, {len(lost)} not answered "
              f"{lost[:5]} (ms before the signal, what the client saw); exit {code}", flush=True)
    print(f"sigterm_new_connections: {sent_total} requests sent before SIGTERM on new "
          f"connections, {lost_total} not answered (anchor: 0)")
    sys.exit(1 if lost_total else 0)


if __name__ == "__main__":
    main()
