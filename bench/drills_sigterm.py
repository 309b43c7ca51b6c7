"""Drill 3 of bench/drills.py: SIGTERM under 20 concurrent clients: in-flight requests answered,
the running job requeued (docs/reliability.md, section 3)."""
import json
import socket
import sqlite3
import threading
import time
from collections import Counter

from drills_common import DrillError, Server, log, wait_for


class IncompleteAnswer(Exception):
    pass


def read_answer(sock):
    """Reads one HTTP response; returns (status, keep_alive) or raises IncompleteAnswer."""
    data = b""
    while b"\r\n\r\n" not in data:
        chunk = sock.recv(65536)
        if not chunk:
            raise IncompleteAnswer("closed before the status line" if not data else
                                   "closed inside the headers")
        data += chunk
    head, body = data.split(b"\r\n\r\n", 1)
    lines = head.decode("latin-1").split("\r\n")
    status = int(lines[0].split()[1])
    headers = {k.strip().lower(): v.strip() for k, v in
               (line.split(":", 1) for line in lines[1:])}
    length = int(headers["content-length"])
    while len(body) < length:
        chunk = sock.recv(65536)
        if not chunk:
            raise IncompleteAnswer(f"closed after {len(body)} of {length} body bytes")
        body += chunk
    return status, headers.get("connection", "").lower() != "close"


def load_client(port, index, requests, signalled, stop, records):
    """Sends requests in a loop on a keep-alive connection (a new one after each close) until
    a connect is refused after SIGTERM or stop is set; appends one record per request."""
    sock = None
    n = index
    while not stop.is_set():
        kind, raw = requests[n % len(requests)]
        n += 1
        rec = {"kind": kind, "sent": None, "outcome": None, "status": None}
        try:
            if sock is None:
                sock = socket.create_connection(("127.0.0.1", port), timeout=30)
            sock.sendall(raw)
            rec["sent"] = time.monotonic()
            rec["status"], keep = read_answer(sock)
            rec["outcome"] = "answered"
            rec["done"] = time.monotonic()
            if not keep:
                sock.close()
                sock = None
        except ConnectionRefusedError:
            rec["outcome"] = "refused"
        except (OSError, ValueError, IncompleteAnswer) as e:
            rec["outcome"] = f"{type(e).__name__}: {e}"
            if sock is not None:
                sock.close()
            sock = None
        records.append(rec)
        if rec["outcome"] == "refused" and signalled.is_set():
            break
    if sock is not None:
        sock.close()


def lost_summary(lost, t_sig):
    if not lost:
        return 0
    ago = sorted((t_sig - r["sent"]) * 1e3 for r in lost)
    return (f"{len(lost)}: {dict(Counter(r['kind'] for r in lost))}, "
            f"{dict(Counter(r['outcome'] for r in lost))}, "
            f"sent {ago[0]:.0f}-{ago[-1]:.0f} ms before SIGTERM")


def batch_body(points):
    pts = [{"mu_s": 0.2 + 0.8 * (i % 100) / 99, "mu_r": 0.05 + 0.45 * (i // 100) / 99,
            "rpm": 5 + 25 * (i % 7) / 6} for i in range(points)]
    return json.dumps({"preset": "paper", "points": pts}).encode()


def http_bytes(method, path, body=b""):
    head = (f"{method} {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
            f"Content-Length: {len(body)}\r\n\r\n")
    return head.encode() + body


def drill_sigterm(args, tmp, report, clients=20, load_s=5.0):
    name = "sigterm"
    db = tmp / "repose.db"
    with Server(args.binary, db, tmp / "serve.log", "--workers", "1",
                "--threads-per-job", "1") as srv:
        srv.start()
        status, job = srv.call("POST", "/v1/jobs", {"preset": "quick", "mu_s": 0.5, "mu_r": 0.1,
                                                    "rpm": 20})
        if status != 202:
            raise DrillError(f"POST /v1/jobs answered {status}: {job}")
        jid = job["id"]
        wait_for(f"job {jid} to run", lambda: srv.job(jid)["status"] == "running", 120)
        batch = batch_body(args.batch_points)
        requests = [("GET /v1/predict", http_bytes("GET", "/v1/predict?mu_s=0.5&mu_r=0.1&rpm=20")),
                    ("GET /v1/jobs", http_bytes("GET", "/v1/jobs")),
                    (f"POST /v1/predict x{args.batch_points}",
                     http_bytes("POST", "/v1/predict", batch))]
        status, _ = srv.request("POST", "/v1/predict", batch)
        report.measure(name, f"POST /v1/predict, {args.batch_points} points",
                       f"{status}, {len(batch)} B body")

        signalled, stop, records = threading.Event(), threading.Event(), []
        threads = [threading.Thread(target=load_client,
                                    args=(srv.port, i, requests, signalled, stop, records))
                   for i in range(clients)]
        for t in threads:
            t.start()
        time.sleep(load_s)
        job_before = srv.job(jid)
        t_sig = time.monotonic()
        signalled.set()
        rc, exit_s = srv.terminate(timeout=15)
        log(f"sigterm: exit status {rc} after {exit_s:.2f} s")
        stop.set()
        for t in threads:
            t.join(60)
        if rc is None:
            srv.kill9()
        log_text = srv.log_since_start()

    before = [r for r in records if r["sent"] is not None and r["sent"] < t_sig]
    lost = [r for r in before if r["outcome"] != "answered"]
    in_flight = [r for r in before if r["outcome"] == "answered" and r["done"] >= t_sig]
    after = Counter("answered" if r["outcome"] == "answered" else
                    "refused" if r["outcome"] == "refused" else "closed unanswered"
                    for r in records if r["sent"] is None or r["sent"] >= t_sig)
    report.measure(name, "requests sent before SIGTERM", f"{len(before)} by {clients} clients "
                   f"in {load_s:.0f} s, status {dict(Counter(r['status'] for r in before))}")
    report.check(name, "in flight at SIGTERM, answered in full", bool(in_flight),
                 f"{len(in_flight)} ({dict(Counter(r['kind'] for r in in_flight))})")
    report.check(name, "sent before SIGTERM, not answered", not lost, lost_summary(lost, t_sig))
    report.measure(name, "tried after SIGTERM", dict(after))
    report.check(name, "exit status / time to exit", rc == 0 and exit_s <= 15,
                 f"{rc} after {exit_s:.2f} s")

    con = sqlite3.connect(db)
    row = con.execute("SELECT status, attempts, progress FROM jobs WHERE id = ?", (jid,)).fetchone()
    con.close()
    report.check(name, "running job after SIGTERM (sqlite)", row[0] == "queued" and row[1] == 0,
                 f"{row[0]}, attempts {row[1]}, progress {row[2]} (was "
                 f"{job_before['status']} {job_before['progress']:.3f} {job_before['phase']})")
    report.check(name, "log: running -> queued (server stopping)",
                 f"job {jid} (quick) running -> queued (server stopping)".encode() in log_text,
                 "present" if b"running -> queued (server stopping)" in log_text else "absent")
    with Server(args.binary, db, tmp / "serve.log", "--workers", "1",
                "--threads-per-job", "1") as srv:
        srv.start()
        again = srv.job(jid)
        rc2, _ = srv.terminate()
    report.check(name, "after restart: GET /v1/jobs/{id}",
                 again["status"] in ("queued", "running") and again["attempts"] == 0,
                 f"{again['status']}, attempts {again['attempts']}, progress "
                 f"{again['progress']:.3f}, phase {again['phase']}")
    report.check(name, "second SIGTERM: exit status", rc2 == 0, rc2)
