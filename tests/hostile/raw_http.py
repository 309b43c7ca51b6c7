"""HTTP over a raw socket, for the hostile-request test (hostile_requests.py).

A request is built byte for byte (nothing re-encodes the target), sent on a fresh connection that
the client half-closes (except on the long-running routes, where the server takes a half-close for
the client hanging up and stops the work), and the one response read back is an Answer, or the
outcome when none came.
"""
from __future__ import annotations

import dataclasses
import json
import re
import socket
import time


# Targets whose work the server stops when the client ends its side of the connection.
LONG_RUNNING_TARGETS = (b"/v1/diagnosis", b"/v1/model/extend", b"/v1/results/import")
# Long-running for one method only: cancelling a sweep (up to 2000 jobs) runs on a compute thread.
LONG_RUNNING_METHOD_TARGETS = ((b"DELETE", b"/v1/sweeps/"),)


def long_running(data):
    """Whether the request is answered on a compute thread (the server's long_running routes),
    where a client that half-closes counts as gone: LONG_RUNNING_TARGETS, whatever the method,
    and LONG_RUNNING_METHOD_TARGETS."""
    parts = data.split(b" ", 2)
    if len(parts) < 2:
        return False
    return parts[1].startswith(LONG_RUNNING_TARGETS) or any(
        parts[0] == m and parts[1].startswith(t) for m, t in LONG_RUNNING_METHOD_TARGETS)


def http_request(method, target, body=b"", content_type=None, headers=(), host="127.0.0.1"):
    """One HTTP/1.1 request with the target byte for byte as given (str parts must be ASCII)."""
    method = method.encode("ascii") if isinstance(method, str) else method
    target = target.encode("ascii") if isinstance(target, str) else target
    body = body.encode("utf-8") if isinstance(body, str) else body
    lines = [method + b" " + target + b" HTTP/1.1", b"Host: " + host.encode("ascii"),
             b"Connection: close"]
    if content_type:
        lines.append(b"Content-Type: " + content_type.encode("ascii"))
    if body or method not in (b"GET", b"DELETE"):
        lines.append(b"Content-Length: %d" % len(body))
    lines += [h.encode("latin-1") if isinstance(h, str) else h for h in headers]
    return b"\r\n".join(lines) + b"\r\n\r\n" + body


@dataclasses.dataclass
class Answer:
    outcome: str  # answered | closed | reset | timeout | refused | unreachable | garbled
    seconds: float = 0.0
    status: int | None = None
    headers: dict = dataclasses.field(default_factory=dict)  # lower-case name -> [values]
    body: bytes = b""
    raw: bytes = b""

    def header(self, name):
        return self.headers.get(name, [""])[0]

    def summary(self):
        if self.outcome != "answered":
            return f"{self.outcome} after {self.seconds * 1e3:.1f} ms" + (
                f", {len(self.raw)} bytes: {clip(self.raw, 200)}" if self.raw else "")
        return f"{self.status} in {self.seconds * 1e3:.1f} ms: {clip(self.body, 300)}"


def parse_response(buf, eof):
    """The response in `buf`, None while incomplete, or a `garbled` Answer."""
    end = buf.find(b"\r\n\r\n")
    if end < 0:
        return Answer("garbled", raw=buf) if eof else None
    lines = buf[:end].decode("latin-1").split("\r\n")
    m = re.fullmatch(r"HTTP/\d\.\d (\d{3})( .*)?", lines[0])  # a server may echo HTTP/9.9
    if not m:
        return Answer("garbled", raw=buf)
    headers = {}
    for line in lines[1:]:
        name, colon, value = line.partition(":")
        if not colon:
            return Answer("garbled", raw=buf)
        headers.setdefault(name.strip().lower(), []).append(value.strip())
    body = buf[end + 4:]
    length = headers.get("content-length")
    if length:
        if not length[0].isdigit():
            return Answer("garbled", raw=buf)
        if len(body) < int(length[0]):
            return Answer("garbled", raw=buf) if eof else None
        body = body[:int(length[0])]
    elif not eof:
        return None  # no length: the body ends with the connection
    return Answer("answered", status=int(m[1]), headers=headers, body=body, raw=buf)


def exchange(port, data, timeout):
    """Sends `data` on a fresh connection, half-closes (not on a long-running route), and reads
    one response."""
    start = time.monotonic()
    deadline = start + timeout

    def done(answer):
        answer.seconds = time.monotonic() - start
        return answer

    try:
        sock = socket.create_connection(("127.0.0.1", port), timeout=timeout)
    except ConnectionRefusedError:
        return done(Answer("refused"))
    except socket.timeout:
        return done(Answer("timeout"))
    except OSError as e:
        return done(Answer("unreachable", raw=str(e).encode()))
    with sock:
        try:
            sock.sendall(data)
            if not long_running(data):
                sock.shutdown(socket.SHUT_WR)
        except socket.timeout:
            return done(Answer("timeout"))
        except OSError:
            pass  # the server answered early (413) or dropped us: read what it sent
        buf = b""
        while True:
            answer = parse_response(buf, eof=False)
            if answer:
                return done(answer)
            if time.monotonic() >= deadline:
                return done(Answer("timeout", raw=buf))
            sock.settimeout(max(deadline - time.monotonic(), 1e-3))
            try:
                chunk = sock.recv(65536)
            except socket.timeout:
                return done(Answer("timeout", raw=buf))
            except OSError:
                return done(parse_response(buf, eof=True) if buf else Answer("reset"))
            if not chunk:
                return done(parse_response(buf, eof=True) if buf else Answer("closed"))
            buf += chunk


def strict_json(raw):
    """JSON as RFC 8259 has it: UTF-8 text, no NaN or Infinity."""
    def reject(name):
        raise ValueError(f"{name} is not JSON")
    return json.loads(raw.decode("utf-8"), parse_constant=reject)


def clip(data, limit):
    """repr of bytes, shortened in the middle past `limit` bytes."""
    if len(data) <= limit:
        return repr(data)
    return f"{data[:limit - 60]!r} ... {data[-60:]!r} ({len(data)} bytes in all)"
