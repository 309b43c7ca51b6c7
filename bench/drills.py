#!/usr/bin/env python3
"""Reliability drills against the real `repose serve` binary (docs/reliability.md).

  kill9     10 x kill -9 at random moments during a 20-job tiny sweep, restart on the same file
  diskfull  the database on a full 4 MiB tmpfs (needs root): clear errors, no job stuck, recovery
  sigterm   SIGTERM under 20 concurrent clients: in-flight requests answered, running job requeued

Each drill runs in its own temporary directory; a result table is printed at the end and the exit
status is 1 when any check failed (the server log tail of a failed drill is printed as well).

  python3 bench/drills.py [--binary PATH] [--only kill9|diskfull|sigterm] [--seed N]
                          [--batch-points N]
"""

import argparse
import datetime
import errno
import http.client
import json
import os
import random
import re
import shutil
import signal
import socket
import sqlite3
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LISTENING = re.compile(rb"listening on http://127\.0\.0\.1:(\d+)")
RECOVERY = re.compile(rb"(\d+) interrupted jobs queued again, (\d+) failed after")
# Text that would betray SQL or SQLite internals in an error body.
SQL_TEXT = re.compile(r"insert\s+into|select\s.*\sfrom|update\s+\w+\s+set|sqlite|or disk is full",
                      re.IGNORECASE)
FINISHED = {"done", "failed", "cancelled"}
SWEEP = {"preset": "tiny",
         "grid": {"mu_s": [0.3, 0.5, 0.7, 0.9, 1.1], "mu_r": [0.05, 0.2], "rpm": [10, 30]}}
IMPORT_CSV = b"rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n10,0.5,0.2,30.5,0.4\n20,0.8,0.35,36.0,0.3\n"


class DrillError(Exception):
    pass


def log(message):
    print(f"[{time.strftime('%H:%M:%S')}] {message}", flush=True)


def wait_for(what, probe, timeout, interval=0.5):
    """Polls probe() until it returns something truthy, which is returned."""
    deadline = time.monotonic() + timeout
    while True:
        value = probe()
        if value:
            return value
        if time.monotonic() > deadline:
            raise DrillError(f"timed out after {timeout:.0f} s waiting for {what}")
        time.sleep(interval)


class Server:
    """One `repose serve` process on a database; its log (stderr) is appended to a file."""

    def __init__(self, binary, db, log_path, *flags):
        self.cmd = [str(binary), "serve", "--db", str(db), "--host", "127.0.0.1", "--port", "0",
                    *flags]
        self.log_path = Path(log_path)
        self.proc = None
        self.port = None
        self.log_offset = 0

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self.running():
            self.kill9()

    def running(self):
        return self.proc is not None and self.proc.poll() is None

    def start(self, timeout=60):
        self.log_offset = self.log_path.stat().st_size if self.log_path.exists() else 0
        with open(self.log_path, "ab") as out:
            self.proc = subprocess.Popen(self.cmd, stdout=out, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            match = LISTENING.search(self.log_since_start())
            if match:
                self.port = int(match.group(1))
                return self
            if self.proc.poll() is not None:
                raise DrillError(f"serve exited with {self.proc.returncode} before listening")
            time.sleep(0.05)
        raise DrillError(f"serve did not log 'listening on' within {timeout} s")

    def log_since_start(self):
        with open(self.log_path, "rb") as f:
            f.seek(self.log_offset)
            return f.read()

    def kill9(self):
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait()

    def terminate(self, timeout=15):
        """SIGTERM; returns (exit status or None on timeout, seconds to exit)."""
        t0 = time.monotonic()
        self.proc.send_signal(signal.SIGTERM)
        try:
            rc = self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            rc = None
        return rc, time.monotonic() - t0

    def request(self, method, path, body=None, timeout=120):
        """One request on its own connection: (status, body bytes)."""
        if isinstance(body, (dict, list)):
            body = json.dumps(body).encode()
        conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=timeout)
        try:
            conn.request(method, path, body=body)
            response = conn.getresponse()
            return response.status, response.read()
        finally:
            conn.close()

    def call(self, method, path, body=None):
        """(status, parsed JSON body)."""
        status, raw = self.request(method, path, body)
        return status, json.loads(raw)

    def job(self, job_id):
        return self.call("GET", f"/v1/jobs/{job_id}")[1]

    def jobs(self):
        return self.call("GET", "/v1/jobs?limit=1000")[1]["jobs"]


class Report:
    """Rows of (drill, item, value, verdict); verdict '' for a plain measurement."""

    def __init__(self):
        self.rows = []

    def measure(self, drill, item, value):
        self.rows.append((drill, item, str(value), ""))

    def check(self, drill, item, ok, value):
        self.rows.append((drill, item, str(value), "ok" if ok else "FAIL"))
        return ok

    def failed(self, drill=None):
        return any(r[3] == "FAIL" and drill in (None, r[0]) for r in self.rows)

    def print(self):
        header = ("drill", "check / measurement", "value", "")
        widths = [max(len(r[i]) for r in [header, *self.rows]) for i in range(4)]
        line = "  ".join("{:<%d}" % w for w in widths)
        print()
        print(line.format(*header).rstrip())
        print("  ".join("-" * w for w in widths))
        for row in self.rows:
            print(line.format(*row).rstrip())


def integrity_and_duplicates(db):
    """(PRAGMA integrity_check, job ids holding more than one result), read with sqlite3."""
    con = sqlite3.connect(db)
    try:
        integrity = con.execute("PRAGMA integrity_check").fetchone()[0]
        dupes = con.execute("SELECT job_id, COUNT(*) FROM results WHERE job_id IS NOT NULL "
                            "GROUP BY job_id HAVING COUNT(*) > 1").fetchall()
        return integrity, dupes
    finally:
        con.close()


def run_seconds(job):
    """Wall seconds of a finished job's last run, from started_at and finished_at."""
    start = datetime.datetime.fromisoformat(job["started_at"])
    return (datetime.datetime.fromisoformat(job["finished_at"]) - start).total_seconds()


# --- drill 1: kill -9 during a sweep --------------------------------------------------------------

def drill_kill9(args, tmp, report):
    """Kill rule: wait for the first result (the typical run time T), then before each kill wait
    until every job already interrupted twice has finished again and a job is running, and kill a
    seeded U(0.15, 0.85) x T later. No job can thus reach the third interruption, which recovery
    turns into `failed` (recover_interrupted(3))."""
    name, kills_wanted = "kill9", 10
    rng = random.Random(args.seed)
    db = tmp / "repose.db"
    t0 = time.monotonic()
    with Server(args.binary, db, tmp / "serve.log", "--workers", "2",
                "--threads-per-job", "1") as srv:
        srv.start()
        status, sweep = srv.call("POST", "/v1/sweeps", SWEEP)
        if status != 202:
            raise DrillError(f"POST /v1/sweeps answered {status}: {sweep}")
        job_ids = sweep["job_ids"]
        log(f"kill9: sweep {sweep['id']} queued {len(job_ids)} jobs")
        wait_for("the first result", lambda: any(j["status"] == "done" for j in srv.jobs()), 1800)
        kills, interrupted, requeued, failed_by_recovery = 0, [], 0, 0
        while kills < kills_wanted:
            jobs = wait_for("a running job and no twice-interrupted job unfinished",
                            lambda: ready_to_kill(srv.jobs()), 1800)
            if all(j["status"] in FINISHED for j in jobs):
                break
            typical = statistics.median(run_seconds(j) for j in jobs if j["status"] == "done")
            time.sleep(rng.uniform(0.15, 0.85) * typical)
            running = [j["id"] for j in srv.jobs() if j["status"] == "running"]
            srv.kill9()
            kills += 1
            interrupted.append(running)
            srv.start()
            recovered = RECOVERY.search(srv.log_since_start())
            requeued += int(recovered.group(1))
            failed_by_recovery += int(recovered.group(2))
            log(f"kill9: kill {kills}/{kills_wanted} with jobs {running} running "
                f"(T = {typical:.1f} s); recovery queued {int(recovered.group(1))} again")
        wait_for("every sweep job to finish",
                 lambda: sum(srv.call("GET", f"/v1/sweeps/{sweep['id']}")[1]["counts"].get(s, 0)
                             for s in FINISHED) == len(job_ids), 1800)
        wall = time.monotonic() - t0
        counts = srv.call("GET", f"/v1/sweeps/{sweep['id']}")[1]["counts"]
        jobs = {j["id"]: j for j in srv.jobs()}
        results = srv.call("GET", "/v1/results?preset=tiny&limit=1000")[1]["results"]
        rc, _ = srv.terminate()

    done_lines = Counter(int(m) for m in re.findall(rb"job (\d+) \(tiny\) running -> done",
                                                     (tmp / "serve.log").read_bytes()))
    per_job = Counter(r["job_id"] for r in results)
    attempts = [jobs[i]["attempts"] for i in job_ids]
    integrity, dupes = integrity_and_duplicates(db)
    con = sqlite3.connect(db)
    with_series = con.execute("SELECT COUNT(DISTINCT job_id) FROM series").fetchone()[0]
    con.close()
    report.measure(name, "wall time (start to last job done)", f"{wall:.0f} s")
    report.check(name, "kill -9 sent", kills == kills_wanted, kills)
    report.measure(name, "jobs running at each kill", " ".join(
        "[" + ",".join(map(str, r)) + "]" for r in interrupted))
    report.measure(name, "jobs requeued (attempts > 0)",
                   f"{sum(a > 0 for a in attempts)} jobs, attempts total {sum(attempts)}, "
                   f"max {max(attempts)}")
    report.check(name, "recovery: requeued = sum of attempts", requeued == sum(attempts),
                 f"{requeued} requeued, {failed_by_recovery} failed after 3 interruptions")
    counts = {k: v for k, v in counts.items() if v}
    report.check(name, "GET /v1/sweeps/{id} counts", counts == {"done": len(job_ids)},
                 json.dumps(counts))
    report.check(name, "GET /v1/jobs: all sweep jobs done",
                 all(jobs[i]["status"] == "done" for i in job_ids),
                 dict(Counter(jobs[i]["status"] for i in job_ids)))
    # At most one: a kill between the commit and its log line would leave none.
    report.check(name, "log: no job logged 'running -> done' twice",
                 max(done_lines.values(), default=0) <= 1,
                 f"{sum(done_lines.values())} lines for {len(done_lines)} jobs")
    report.check(name, "GET /v1/results: one result per job",
                 len(results) == len(job_ids) and all(per_job[i] == 1 for i in job_ids),
                 f"{len(results)} results for {len(per_job)} job ids")
    report.check(name, "sqlite: job ids with > 1 result", not dupes, dupes or "none")
    report.check(name, "sqlite: jobs with a series", with_series == len(job_ids), with_series)
    report.check(name, "PRAGMA integrity_check", integrity == "ok", integrity)
    report.check(name, "SIGTERM at the end: exit status", rc == 0, rc)


def ready_to_kill(jobs):
    """The job list once a kill may be timed (or the sweep is over), else None."""
    if all(j["status"] in FINISHED for j in jobs):
        return jobs
    twice = any(j["attempts"] >= 2 and j["status"] not in FINISHED for j in jobs)
    running = any(j["status"] == "running" for j in jobs)
    return jobs if running and not twice else None


# --- drill 2: full disk ---------------------------------------------------------------------------

def fill(path):
    """Writes zeros to path until the file system refuses (ENOSPC); returns the bytes written."""
    written = 0
    chunk = bytes(64 * 1024)
    with open(path, "wb", buffering=0) as f:
        try:
            while True:
                written += f.write(chunk)
        except OSError as e:
            if e.errno != errno.ENOSPC:
                raise
    return written


def check_refused(report, name, item, status, body):
    """A write refused on a full disk: 507 storage_full, JSON error, no SQL text."""
    text = body.decode("utf-8", "replace")
    try:
        code = json.loads(text)["error"]["code"]
    except (ValueError, KeyError, TypeError):
        code = None
    report.check(name, item, status == 507 and code == "storage_full" and not SQL_TEXT.search(text),
                 f"{status} {text[:110]}")


def drill_diskfull(args, tmp, report):
    name = "diskfull"
    if os.geteuid() != 0:
        report.measure(name, "skipped", "needs root to mount a tmpfs")
        log("diskfull: skipped (not root)")
        return
    mnt = tmp / "tmpfs"
    mnt.mkdir()
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=4m", "tmpfs", str(mnt)], check=True)
    try:
        with Server(args.binary, mnt / "repose.db", tmp / "serve.log", "--workers", "1",
                    "--threads-per-job", "2") as srv:
            diskfull_with_server(srv, mnt, report)
    finally:
        subprocess.run(["umount", str(mnt)], check=False)


def diskfull_with_server(srv, mnt, report):
    name = "diskfull"
    srv.start()
    # A: space returns while the worker retries the result write (every 2 s): the job is done.
    jid, space_back = full_disk_run(srv, mnt, report, mu_s=0.5, full_until_attempt=2,
                                    probe_api=True)
    try:
        final = wait_for(f"job {jid} to finish once space returned",
                         lambda: (j := srv.job(jid))["status"] in FINISHED and j, 60)
        report.check(name, "A space back: job finished", final["status"] == "done",
                     f"{final['status']} {time.monotonic() - space_back:.1f} s after")
    except DrillError as e:
        report.check(name, "A space back: job finished", False, f"{e}; {srv.job(jid)['status']}")
    # B: the disk stays full past the 15 attempts: the job must end failed, not stay running.
    jid, space_back = full_disk_run(srv, mnt, report, mu_s=0.9, full_until_attempt=16,
                                    probe_api=False)
    try:
        final = wait_for(f"job {jid} to finish once space returned",
                         lambda: (j := srv.job(jid))["status"] in FINISHED and j, 60)
        report.check(name, "B space back: job failed with the reason",
                     final["status"] == "failed" and "could not be stored" in final["error"],
                     f"{final['status']} {time.monotonic() - space_back:.1f} s after: "
                     f"{final['error']}")
    except DrillError as e:
        report.check(name, "B space back: job failed with the reason", False,
                     f"{e}; {srv.job(jid)['status']}")

    status, later = srv.call("POST", "/v1/jobs", {"preset": "tiny", "mu_s": 0.7, "mu_r": 0.1,
                                                  "rpm": 20})
    report.check(name, "space back: POST /v1/jobs", status == 202, status)
    if status == 202:
        final = wait_for(f"job {later['id']} to finish",
                         lambda: (j := srv.job(later["id"]))["status"] in FINISHED and j, 900)
        report.check(name, "space back: later job", final["status"] == "done",
                     f"{final['status']} in {run_seconds(final):.0f} s")
    status, body = srv.request("POST", "/v1/results/import?preset=quick&source=drill", IMPORT_CSV)
    report.check(name, "space back: import", status == 200, f"{status} {body[:60].decode()}")
    running = [j["id"] for j in srv.jobs() if j["status"] == "running"]
    report.check(name, "jobs left running", not running, running or "none")
    rc, seconds = srv.terminate()
    report.check(name, "SIGTERM: exit status", rc == 0, f"{rc} after {seconds:.1f} s")
    integrity, _ = integrity_and_duplicates(mnt / "repose.db")
    report.check(name, "PRAGMA integrity_check", integrity == "ok", integrity)


def full_disk_run(srv, mnt, report, mu_s, full_until_attempt, probe_api):
    """Queues a tiny job, fills the disk once it rotates, waits until the worker has failed to
    record the outcome full_until_attempt times, then deletes the filler; returns the job id
    and the moment the space came back."""
    name, phase = "diskfull", "A" if probe_api else "B"
    status, job = srv.call("POST", "/v1/jobs", {"preset": "tiny", "mu_s": mu_s, "mu_r": 0.1,
                                                "rpm": 20})
    if status != 202:
        raise DrillError(f"POST /v1/jobs answered {status}: {job}")
    jid = job["id"]
    wait_for(f"job {jid} to rotate", lambda: srv.job(jid).get("phase") == "rotate", 900)
    filler = mnt / "filler"
    written = fill(filler)
    free = os.statvfs(mnt).f_bavail * os.statvfs(mnt).f_frsize
    log(f"diskfull: job {jid} rotating; filler {written} B written, {free} B free")
    report.measure(name, f"{phase} job {jid}: filler written / free", f"{written} B / {free} B")
    if probe_api:
        status, _ = srv.request("GET", "/v1/health")
        report.check(name, "disk full: GET /v1/health", status == 200, status)
        status, body = srv.request("POST", "/v1/jobs",
                                   {"preset": "tiny", "mu_s": 1.1, "mu_r": 0.1, "rpm": 20})
        check_refused(report, name, "disk full: POST /v1/jobs", status, body)
        status, body = srv.request("POST", "/v1/results/import?preset=quick&source=drill",
                                   IMPORT_CSV)
        check_refused(report, name, "disk full: POST /v1/results/import", status, body)
    marker = f"job {jid} (tiny): recording the outcome failed (attempt {full_until_attempt})"
    wait_for(f"'{marker}' in the log", lambda: marker.encode() in srv.log_since_start(), 900)
    during = srv.job(jid)["status"]
    status, _ = srv.request("GET", "/v1/health")
    report.check(name, f"{phase} run ended, {full_until_attempt} failed writes: job / health",
                 during == "running" and status == 200, f"{during} / {status}")
    filler.unlink()
    return jid, time.monotonic()


# --- drill 3: SIGTERM drains in-flight requests ---------------------------------------------------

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


DRILLS = {"kill9": drill_kill9, "diskfull": drill_diskfull, "sigterm": drill_sigterm}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--binary", type=Path, default=ROOT / "build/release/server/repose")
    parser.add_argument("--only", choices=sorted(DRILLS))
    parser.add_argument("--seed", type=int, default=12, help="seed of the kill -9 timing")
    parser.add_argument("--batch-points", type=int, default=10000,
                        help="points per POST /v1/predict in the sigterm drill")
    args = parser.parse_args()
    if not os.access(args.binary, os.X_OK):
        sys.exit(f"no executable {args.binary}")
    report = Report()
    for name, drill in DRILLS.items():
        if args.only and args.only != name:
            continue
        tmp = Path(tempfile.mkdtemp(prefix=f"repose-drill-{name}-"))
        t0 = time.monotonic()
        log(f"{name}: start in {tmp}")
        try:
            drill(args, tmp, report)
        except Exception as e:  # a drill that cannot go on is one failed row, the others still run
            report.check(name, "drill completed", False, f"{type(e).__name__}: {e}")
        report.measure(name, "drill time", f"{time.monotonic() - t0:.0f} s")
        if report.failed(name) and (tmp / "serve.log").exists():
            tail = (tmp / "serve.log").read_text(errors="replace").splitlines()[-40:]
            print(f"--- {name}: server log tail ---", *tail, "---", sep="\n")
        shutil.rmtree(tmp, ignore_errors=True)
    report.print()
    return 1 if report.failed() else 0


if __name__ == "__main__":
    sys.exit(main())
