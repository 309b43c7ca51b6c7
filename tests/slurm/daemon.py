"""`repose serve` as the Slurm test runs it (tests/slurm/slurm_executor_test.py): on 127.0.0.1 with
a free port, one log per start, with a small JSON client. Standard library only."""
import json
import os
import re
import signal
import subprocess
import time
import urllib.error
import urllib.request


class Daemon:
    def __init__(self, binary, folder, args, env=None):
        self.binary, self.folder, self.args = binary, folder, args
        self.env = env or dict(os.environ)
        self.db = os.path.join(folder, "repose.db")
        self.proc, self.port, self.starts, self.log_path = None, 0, 0, None

    def start(self):
        self.starts += 1
        self.log_path = os.path.join(self.folder, f"serve-{self.starts}.log")
        with open(self.log_path, "wb") as log:
            self.proc = subprocess.Popen(
                [self.binary, "serve", "--db", self.db, "--port", "0", *self.args],
                stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT, env=self.env)
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            m = re.search(r"listening on http://127\.0\.0\.1:(\d+)", self.log())
            if m:
                self.port = int(m[1])
                return self
            if self.proc.poll() is not None:
                raise RuntimeError("repose serve ended at start:\n" + self.tail())
            time.sleep(0.05)
        raise RuntimeError("repose serve did not start in 30 s:\n" + self.tail())

    def log(self):
        with open(self.log_path, "rb") as f:
            return f.read().decode("utf-8", "replace")

    def tail(self, lines=30):
        return "\n".join(self.log().splitlines()[-lines:])

    def request(self, method, path, body=None):
        data = None if body is None else json.dumps(body).encode()
        req = urllib.request.Request(f"http://127.0.0.1:{self.port}{path}", data=data,
                                     method=method, headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=30) as r:
                return r.status, json.loads(r.read() or b"null")
        except urllib.error.HTTPError as e:
            return e.code, json.loads(e.read() or b"null")

    def get(self, path):
        status, body = self.request("GET", path)
        if status != 200:
            raise RuntimeError(f"GET {path}: {status} {body}")
        return body

    def stop(self):
        if self.proc and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                return self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        return None

    def kill9(self):
        self.proc.kill()
        self.proc.wait()
