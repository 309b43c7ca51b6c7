#!/usr/bin/env python3
"""Idle connections at the file-descriptor limit (issue 30, item 9): `repose serve` started with
a limit of 256 descriptors gets 400 idle connections. Before, the acceptor spun on EMFILE (a third
of a core) and GET /v1/health hung; now connections past the cap make idle ones close, the
acceptor waits between failed accepts, and health answers.

    fd_limit_test.py REPOSE
"""
import re
import resource
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

FD_LIMIT = 256
IDLE = 400
CPU_LIMIT = 0.15  # of a core, while the idle connections stay open (it spun at 0.3-1)


def fail(why):
    print("fd_limit_test: FAIL: " + why)
    sys.exit(1)


def cpu_seconds(pid):
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / __import__("os").sysconf("SC_CLK_TCK")


def health(port, timeout):
    """The status line of GET /v1/health on a new connection, or b"no answer", and the seconds."""
    started = time.monotonic()
    data = b""
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=timeout) as s:
            s.sendall(b"GET /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n")
            while True:
                chunk = s.recv(65536)
                if not chunk:
                    break
                data += chunk
    except OSError:
        pass
    return data.split(b"\r\n", 1)[0] or b"no answer", time.monotonic() - started


def main():
    repose = sys.argv[1]
    resource.setrlimit(resource.RLIMIT_NOFILE, (4096, resource.getrlimit(resource.RLIMIT_NOFILE)[1]))
    with tempfile.TemporaryDirectory() as tmp:
        log = Path(tmp) / "serve.log"
        proc = subprocess.Popen(
            [repose, "serve", "--db", f"{tmp}/r.db", "--port", "0", "--workers", "1"],
            stdout=open(log, "w"), stderr=subprocess.STDOUT,
            preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_NOFILE, (FD_LIMIT, FD_LIMIT)))
        try:
            port = None
            for _ in range(300):
                found = re.findall(r"listening on http://127\.0\.0\.1:(\d+)", log.read_text())
                if found:
                    port = int(found[-1])
                    break
                time.sleep(0.1)
            if port is None:
                fail("the server did not start: " + log.read_text())
            idle = []
            for _ in range(IDLE):
                s = socket.socket()
                s.setblocking(False)
                s.connect_ex(("127.0.0.1", port))
                idle.append(s)
            time.sleep(1.0)
            before = cpu_seconds(proc.pid)
            time.sleep(2.0)
            used = (cpu_seconds(proc.pid) - before) / 2.0
            status, seconds = health(port, 10)
            print(f"fd_limit_test: {IDLE} idle connections at a limit of {FD_LIMIT} descriptors: "
                  f"the server used {used:.2f} of a core; health answered {status.decode()} in "
                  f"{seconds * 1e3:.0f} ms")
            if used > CPU_LIMIT:
                fail(f"the server used {used:.2f} of a core with idle connections (at most "
                     f"{CPU_LIMIT})")
            if not status.endswith(b"200 OK") or seconds > 2.0:
                fail(f"health answered {status!r} in {seconds:.2f} s")
            for s in idle:
                s.close()
        finally:
            proc.terminate()
            proc.wait(30)
        if proc.returncode != 0:
            fail(f"repose serve exited with {proc.returncode}")
    print("fd_limit_test: ok")


if __name__ == "__main__":
    main()
