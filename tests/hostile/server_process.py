"""The server process of the hostile-request test (hostile_requests.py): `repose serve` on
127.0.0.1 with a free port, started again after a crash on the same database."""
import os
import re
import signal
import subprocess
import time


class SetupError(Exception):
    """The test could not run (the binary would not start, the legitimate job was refused)."""


def exit_text(code):
    """A process's end in words (None: it did not end in time and was killed)."""
    if code is None:
        return "no exit within 30 s (killed)"
    if code < 0:
        return f"signal {signal.Signals(-code).name}"
    return f"exit code {code}"


class Server:
    """`repose serve` on 127.0.0.1 with a free port; stdout and stderr go to one log per start."""

    def __init__(self, binary, folder):
        self.binary, self.folder = binary, folder
        self.db = os.path.join(folder, "repose.db")
        self.proc, self.port, self.starts, self.log_path = None, 0, 0, None

    def start(self):
        self.starts += 1
        self.log_path = os.path.join(self.folder, f"server-{self.starts}.log")
        with open(self.log_path, "wb") as log:
            try:
                self.proc = subprocess.Popen(
                    [self.binary, "serve", "--db", self.db, "--host", "127.0.0.1", "--port", "0",
                     "--workers", "1", "--threads-per-job", "1"],
                    stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT)
            except OSError as e:
                raise SetupError(f"cannot run {self.binary}: {e}") from None
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            m = re.search(r"listening on http://127\.0\.0\.1:(\d+)", self.log())
            if m:
                self.port = int(m[1])
                return
            if self.proc.poll() is not None:
                raise SetupError(f"repose serve ended at start ({exit_text(self.proc.returncode)})"
                                 f":\n{self.tail()}")
            time.sleep(0.02)
        raise SetupError(f"repose serve did not start in 30 s:\n{self.tail()}")

    def log(self):
        with open(self.log_path, "rb") as f:
            return f.read().decode("utf-8", "replace")

    def tail(self, lines=25):
        return "\n".join(self.log().splitlines()[-lines:])

    def dead(self, grace=0.0):
        """Whether the process has ended, waiting up to `grace` seconds for it to."""
        deadline = time.monotonic() + grace
        while self.proc.poll() is None:
            if time.monotonic() >= deadline:
                return False
            time.sleep(0.01)
        return True

    def stop(self, timeout=30):
        """SIGTERM, then the exit code (None if it did not exit in time and was killed)."""
        self.proc.send_signal(signal.SIGTERM)
        try:
            return self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            self.kill()
            return None

    def kill(self):
        if self.proc and self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
