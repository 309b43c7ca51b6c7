"""What the reliability drills (bench/drills.py) share: the `repose serve` process and its HTTP
calls, polling, the result table, and reading the database file with sqlite3."""
import datetime
import http.client
import json
import re
import signal
import sqlite3
import subprocess
import time
from pathlib import Path

LISTENING = re.compile(rb"listening on http://127\.0\.0\.1:(\d+)")
FINISHED = {"done", "failed", "cancelled"}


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
