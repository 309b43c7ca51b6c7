#!/usr/bin/env python3
"""Hostile-request test of the real `repose serve` binary (issue 12, item 3).

    hostile_requests.py BINARY [--seed S] [--count N] [--budget-s T] [--show K] ...

Starts `BINARY serve` on 127.0.0.1 (a free port, a fresh SQLite file in a temporary folder, one
worker with one thread), queues one legitimate tiny job, then sends

  1. every request issue 12 names (D1, D2, D3, D5, D6), and
  2. a seeded, reproducible set of generated hostile requests: mutated targets, garbage query
     parameters, JSON and CSV bodies that are each invalid by construction, malformed HTTP,
     non-HTTP bytes, and in-range predictions,

and checks that

  - the daemon never dies (after a crash it is restarted on the same database, so one run lists
    every failure; the generated phase stops after --max-crashes crashes);
  - a well-formed HTTP request gets a 4xx whose body is {"error":{"code","message","field"}}
    (in-range predictions: 200 with every aor_deg in (0, 90), or such a 4xx); never 2xx or 5xx;
  - malformed HTTP and non-HTTP bytes get such a 4xx or a closed connection;
  - GET /v1/health answers 200 within --health-limit-s every --health-every requests;
  - nothing a refused request carried is stored, and /v1/results, /v1/measurements and
    /v1/model/versions answer 200 with JSON;
  - the legitimate job ends `done`, and SIGTERM stops the daemon with exit code 0.

Every request is raw bytes on its own connection (`Connection: close`; nothing re-encodes the
target). The client half-closes after sending, so a server waiting for more bytes sees the end.
Exit status: 0 clean, 1 violations (the first --show printed with their exact bytes), 2 when the
test itself could not run.
"""
from __future__ import annotations

import argparse
import collections
import dataclasses
import json
import math
import os
import random
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time

LEGIT_JOB = b'{"preset":"tiny","mu_s":0.5,"mu_r":0.1,"rpm":20}'
RESULTS_CSV = b"rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n10,0.5,0.2,30.5,0.4\n20,0.8,0.35,36.0,0.3\n"
MEASUREMENTS_CSV = (b"rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n5,0.8,0.35,37.25,0.33\n"
                    b"10,0.8,0.35,37.94,1.4\n20,0.8,0.35,40.28,0.67\n")


class SetupError(Exception):
    """The test could not run (the binary would not start, the legitimate job was refused)."""


# --- HTTP over a raw socket ---------------------------------------------------------------------


def http_request(method, target, body=b"", content_type=None, headers=()):
    """One HTTP/1.1 request with the target byte for byte as given (str parts must be ASCII)."""
    method = method.encode("ascii") if isinstance(method, str) else method
    target = target.encode("ascii") if isinstance(target, str) else target
    body = body.encode("utf-8") if isinstance(body, str) else body
    lines = [method + b" " + target + b" HTTP/1.1", b"Host: 127.0.0.1", b"Connection: close"]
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
    """Sends `data` on a fresh connection, half-closes, and reads one response."""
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


# --- what an answer must be ---------------------------------------------------------------------


@dataclasses.dataclass
class Case:
    group: str  # what kind of request, e.g. "D1" or "json/truncate"
    label: str  # one line saying what it is
    data: bytes
    expect: str = "error"  # error | error_or_close | predict
    status: int | None = None  # an exact status the answer must have


def error_body_problem(answer):
    """Why the body is not {"error":{"code":str,"message":str,"field":str|null}}, or None."""
    ctype = answer.header("content-type")
    if not ctype.startswith("application/json"):
        return f"Content-Type {ctype!r}, not application/json"
    try:
        doc = strict_json(answer.body)
    except ValueError as e:
        return f"the body is not JSON ({e})"
    err = doc.get("error") if isinstance(doc, dict) else None
    if not isinstance(err, dict):
        return "the body has no error object"
    if not isinstance(err.get("code"), str) or not err["code"]:
        return "error.code is not a non-empty string"
    if not isinstance(err.get("message"), str):
        return "error.message is not a string"
    if "field" not in err or not isinstance(err["field"], (str, type(None))):
        return "error.field is not a string or null"
    return None


def prediction_problem(answer):
    """Why a 200 from a predict route is not a physical prediction, or None."""
    try:
        doc = strict_json(answer.body)
    except ValueError as e:
        return f"the body is not JSON ({e})"
    points = doc.get("predictions", [doc]) if isinstance(doc, dict) else None
    if not isinstance(points, list):
        return "no predictions"
    for i, p in enumerate(points):
        aor = p.get("aor_deg") if isinstance(p, dict) else None
        if not isinstance(aor, (int, float)) or not 0 < aor < 90:
            return f"prediction {i}: aor_deg {aor!r} is not in (0, 90)"
        for key in ("ci95_deg", "pi95_deg"):
            pair = p.get(key)
            if not (isinstance(pair, list) and len(pair) == 2
                    and all(isinstance(v, (int, float)) for v in pair)):
                return f"prediction {i}: {key} {pair!r} is not two numbers"
    return None


def judge(case, answer):
    """The (kind, detail) violations of one answer, given what the request must get."""
    if answer.outcome in ("closed", "reset"):
        if case.expect == "error_or_close":
            return []
        return [("no answer", f"connection {answer.outcome} without a response")]
    if answer.outcome != "answered":
        return [(answer.outcome, answer.summary())]
    found = []
    if "x-injected" in answer.headers:
        found.append(("header injection", "the response carries the injected X-Injected header"))
    status = answer.status
    if status >= 500:
        found.append(("5xx", answer.summary()))
    elif case.expect == "predict" and status == 200:
        problem = prediction_problem(answer)
        if problem:
            found.append(("unphysical prediction", f"{problem}: {clip(answer.body, 300)}"))
    elif status < 400:
        found.append(("accepted", f"{answer.summary()} (the request is invalid)"))
    elif case.status and status != case.status:
        found.append(("wrong status", f"{status}, not {case.status}: {clip(answer.body, 300)}"))
    if status >= 400:
        problem = error_body_problem(answer)
        if problem:
            found.append(("bad error body", f"{problem}: {clip(answer.body, 300)}"))
    return found


# --- the requests issue 12 names ----------------------------------------------------------------


def issue_cases():
    """Every request issue 12 names, as a Case each."""
    deep = "[" * 200000 + "]" * 200000
    grid = '"grid":{"mu_s":[0.5],"mu_r":[0.1],"rpm":[10]}'
    poisoned = b"rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n" + b"".join(
        b"1e-300,%s,0.1,30,1e-300\n" % mu for mu in (b"0.2", b"0.4", b"0.6", b"0.8"))

    def get(group, target, **kw):
        return Case(group, f"GET {target}", http_request("GET", target), **kw)

    def post(group, target, body, what, ctype="application/json", **kw):
        return Case(group, f"POST {target}, {what}", http_request("POST", target, body, ctype),
                    **kw)

    return [
        get("D1", "/%FF"),
        get("D1", "/v1/jobs/%FF"),
        Case("D1", "DELETE /v1/jobs/%FF", http_request("DELETE", "/v1/jobs/%FF")),
        get("D1", "/v1/sweeps/%FF"),
        get("D1", "/%c0%ae%c0%ae/etc/passwd"),
        get("D1", "/v1/predict?mu_s=0.5&mu_r=0.1&rpm=20&%C3=1"),
        get("D1", "/v1/diagnosis?dataset=%FF"),
        post("D1", "/v1/results/import?preset=quick", b"\xff" + RESULTS_CSV,
             "a CSV whose first byte is 0xFF", "text/csv"),
        post("D1", "/v1/measurements?name=d1", b"\xff" + MEASUREMENTS_CSV,
             "a CSV whose first byte is 0xFF", "text/csv"),
        post("D2", "/v1/sweeps", '{"preset":"tiny","base":{"x":' + deep + "}," + grid + "}",
             "base.x nested 200,000 deep (400 KB)"),
        post("D2", "/v1/jobs", '{"preset":"tiny","x":' + deep + "}", "x nested 200,000 deep"),
        post("D2", "/v1/predict", '{"points":' + deep + "}", "points nested 200,000 deep"),
        post("D2", "/v1/calibrate", '{"measurements":' + deep + "}",
             "measurements nested 200,000 deep"),
        post("D2", "/v1/measurements", '{"name":"d2","rows":' + deep + "}",
             "rows nested 200,000 deep"),
        post("D3", "/v1/results/import?preset=quick&source=%FF", RESULTS_CSV, "a valid CSV",
             "text/csv"),
        post("D3", "/v1/measurements?name=%FF", MEASUREMENTS_CSV, "a valid CSV", "text/csv"),
        get("D5", "/v1/predict?mu_s=0&mu_r=0&rpm=200&diameter_m=10", expect="predict"),
        post("D6", "/v1/sweeps",
             '{"preset":"tiny","grid":{"mu_s":[0.5],"mu_r":[0.1],"rpm":[1e-400]}}',
             "grid rpm [1e-400]"),
        post("D6", "/v1/jobs", '{"preset":"tiny","mu_s":0.5,"mu_r":0.1,"rpm":1e-400}',
             "rpm 1e-400"),
        post("D6", "/v1/sweeps", '{"preset":"tiny","design":"sobol","n":1.5,"seed":1}',
             "sobol n 1.5"),
        post("D6", "/v1/sweeps", '{"preset":"tiny","design":"sobol","n":2,"seed":1.5}',
             "sobol seed 1.5"),
        post("D6", "/v1/jobs",
             '{"preset":"paper","duration_s":600,"mode":"fixed","sample_interval_s":0.01}',
             "a paper job of 600 s sampled every 0.01 s", status=422),
        post("D6", "/v1/results/import?preset=quick", poisoned,
             "four rows of rpm 1e-300 and aor_sd_deg 1e-300", "text/csv"),
    ]


# --- the generated requests ---------------------------------------------------------------------

# Every route and the methods it answers.
ROUTES = {
    "/": {"GET"}, "/openapi.json": {"GET"}, "/metrics": {"GET"}, "/v1/health": {"GET"},
    "/v1/jobs": {"GET", "POST"}, "/v1/jobs/{id}": {"GET", "DELETE"},
    "/v1/jobs/{id}/series": {"GET"}, "/v1/sweeps": {"POST"}, "/v1/sweeps/{id}": {"GET"},
    "/v1/results": {"GET"}, "/v1/results/import": {"POST"}, "/v1/model": {"GET"},
    "/v1/model/versions": {"GET"}, "/v1/predict": {"GET", "POST"}, "/v1/predict/rpm": {"GET"},
    "/v1/calibrate": {"POST"}, "/v1/measurements": {"GET", "POST"}, "/v1/diagnosis": {"GET"},
    "/v1/model/extend": {"POST"},
}
# Decoded bytes that route paths are made of; a path holding any other byte matches no route.
ROUTE_BYTES = set(b"abcdefghijklmnopqrstuvwxyz0123456789-._/")
PRESETS = ["paper", "quick", "tiny"]

# Percent-escaped bytes that are not UTF-8: overlong forms, surrogates, past U+10FFFF, truncated.
BAD_UTF8 = ["%FF", "%FE", "%C0%AE", "%C0%AF", "%C1%BF", "%E0%80%AE", "%F0%80%80%AF", "%ED%A0%80",
            "%ED%BF%BF", "%F4%90%80%80", "%F8%88%80%80%80", "%C3", "%E2%82", "%80", "%BF%BF"]
BAD_ESCAPES = ["%", "%G0", "%0G", "%zz", "%%", "%x", "%-1", "%+1", "%%41"]
ODD_UNICODE = ["%00", "%C3%A9", "%F0%9F%99%82", "%EF%BB%BF", "%E2%80%AE", "%0D%0A", "%7F",
               "%252e%252e%252f", "%5C", "%20"]
TRAVERSALS = ["/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/..%2f..%2fetc%2fpasswd",
              "/%c0%ae%c0%ae/etc/passwd", "/v1/..%5c..%5cwindows%5cwin.ini",
              "/static/../../../etc/shadow", "//etc/passwd", "/v1/jobs/../../../etc/passwd",
              "/%2e%2e%2f%2e%2e%2fetc%2fpasswd", "/....//....//etc/passwd"]
# Query values that are no number anywhere (from_chars and JSON alike).
NOT_NUMBERS = ["", "abc", "NaN", "nan", "inf", "-inf", "Infinity", "1e309", "-1e309", "0x10",
               "1.2.3", "1e", "--1", "%2B1", "%201", "1%00", "%FF", "%C3", "%D9%A1", "1,5", "5%205",
               "null", "true", "%E2%88%9E"]
NOT_INTEGERS = NOT_NUMBERS + ["1.5", "1e3", "99999999999999999999", "0.0"]
# The GET routes that refuse unknown query parameters: parameter -> values it refuses.
QUERY_ROUTES = {
    "/v1/jobs": {"status": ["", "QUEUED", "done%20", "x", "%FF", "running%00", "queued,done"],
                 "limit": NOT_INTEGERS + ["0", "-1", "100001"],
                 "offset": NOT_INTEGERS + ["-1", "9223372036854775807"]},
    "/v1/results": {"preset": ["", "big", "TINY", "tiny%00", "%FF", "paper,quick", "tiny%20"],
                    "limit": NOT_INTEGERS + ["0", "-1", "100001"],
                    "offset": NOT_INTEGERS + ["-1", "9223372036854775807"],
                    "format": ["", "xml", "CSV", "json%00", "%FF"]},
    "/v1/model": {"preset": ["", "big", "TINY", "%FF", "paper%0D%0AX-Injected:%201"]},
    "/v1/model/versions": {"preset": ["", "big", "Quick", "%C3", "tiny%20"]},
    "/v1/predict": {"mu_s": NOT_NUMBERS + ["-1", "3", "1e9"],
                    "mu_r": NOT_NUMBERS + ["-1", "3", "1e9"],
                    "rpm": NOT_NUMBERS + ["0", "-5", "0.05", "201", "1e9", "1e-400"],
                    "diameter_m": NOT_NUMBERS + ["0", "-1", "0.001", "11", "1e9"],
                    "preset": ["", "big", "PAPER", "%FF"]},
    "/v1/predict/rpm": {"mu_s": NOT_NUMBERS + ["-1", "3"], "mu_r": NOT_NUMBERS + ["-1", "3"],
                        "aor_deg": NOT_NUMBERS + ["-1", "91", "1e9"],
                        "diameter_m": NOT_NUMBERS + ["0", "11"], "preset": ["", "big", "%FF"],
                        "extrapolate": ["", "yes", "1", "TRUE", "%FF"]},
    "/v1/diagnosis": {"dataset": ["nosuch", "", "%FF", "%00", "a" * 300, "..%2f..%2fx"],
                      "baseline": ["", "nope", "%FF"], "preset": ["", "big", "%FF"],
                      "alpha": NOT_NUMBERS + ["0", "0.6", "-1", "1"]},
}
REQUIRED_QUERY = {"/v1/predict": ["mu_s", "mu_r", "rpm"],
                  "/v1/predict/rpm": ["mu_s", "mu_r", "aor_deg"], "/v1/diagnosis": ["dataset"]}
GOOD_QUERY = {"status": "queued", "limit": "10", "offset": "0", "preset": "paper", "format": "json",
              "mu_s": "0.5", "mu_r": "0.1", "rpm": "20", "diameter_m": "0.14", "aor_deg": "38",
              "extrapolate": "true", "dataset": "nosuch", "baseline": "refit", "alpha": "0.05"}
UNKNOWN_NAMES = ["x", "Mu_s", "mu_s%20", "%20rpm", "rpm%00", "%FF", "%C3", "%C0%AE", "__proto__",
                 "a" * 500, "%E2%80%AE", "preset[]", "limit%5B0%5D", "%0D%0AX-Injected:%201", "="]
# Path ids that name no job or sweep (nothing here parses to a small positive integer).
BAD_IDS = ["0", "-1", "-0", "00", "1.0", "1e3", "0x1", "abc", "%201", "1%00", "%2B1", "1+1",
           "99999999999999999999", "9223372036854775808", "-9223372036854775809", "%FF", "1%FF",
           "%C3%A9", "%E2%80%AE1", "NaN", "%00", "1;2", "1,2", "%2e%2e", "%7Bid%7D", "%D9%A1",
           "1%0D%0AX-Injected:%201"]
# Header lines a well-formed request may carry; none makes a refused request valid.
ODD_HEADERS = [b"Accept: \xff\xfe", b"Accept: text/csv", b"Content-Type: text/csv\xff",
               b"Authorization: Bearer \xff\xc0\xae", b"User-Agent: \xc3", b"X-Forwarded-For: \xff",
               b"Accept: */*; q=NaN", b"Cookie: a=\xff", b"Accept-Encoding: gzip\x80"]
OTHER_METHODS = ["PUT", "PATCH", "OPTIONS", "TRACE", "PROPFIND", "FOO", "get", "Get", "GETS",
                 "POSTX", "M-SEARCH", "BREW", "LINK", "DELETE", "POST", "GET"]

# JSON fields the poisons below break, with values each refuses. Every number field of the
# service has a lower bound >= 0 and an upper bound < 1e15.
NUMBER_BAD = ['"abc"', '"0.5"', "[]", "[0.5]", "{}", "true", '""', "-1", "-0.001", "-1e6", "1e15",
              "1e309", "-1e309", "1" + "0" * 400, '{"$gt":0}']
STRING_BAD = ["5", "[]", "{}", "true", '"nope"', '""', '"TINY"', '"tiny "', '"tiny\\u0000"',
              '"\\u00ff"', '["tiny"]']
BOOL_BAD = ['"true"', "1", "0", "[]", '"yes"', "{}"]
SPEC_FIELDS = {
    "preset": STRING_BAD, "mu_s": NUMBER_BAD, "mu_r": NUMBER_BAD,
    "rpm": NUMBER_BAD + ["0", "0.05", "1e-400", "201"], "fill_fraction": NUMBER_BAD + ["0.9"],
    "duration_s": NUMBER_BAD + ["601"], "drum_diameter_m": NUMBER_BAD + ["0", "3"],
    "restitution": NUMBER_BAD + ["0", "1.5"], "sample_interval_s": NUMBER_BAD + ["0", "2"],
    "seed": ["1.5", "-1", "1e30", '"1"', "[]", "18446744073709551615", "99999999999999999999"],
    "max_particles": ["0", "-1", "1.5", "1e9", '"5"', "-9223372036854775809"],
    "mode": STRING_BAD, "modulus_convention": STRING_BAD, "periodic_axial": BOOL_BAD,
    # a friction may be infinite: 1e309 and 1e400 parse to +inf, which it takes
    "cylinder_mu_s": [v for v in NUMBER_BAD if v not in ("1e309", "1" + "0" * 400)]
    + ['"-inf"', '"Infinity"'],
    "gravity_m_s2": NUMBER_BAD,
}
# A sweep's base: its preset is replaced by the sweep's own, so it is no poison there.
BASE_FIELDS = {k: v for k, v in SPEC_FIELDS.items() if k != "preset"}
POINT_FIELDS = {"mu_s": NUMBER_BAD + ["3"], "mu_r": NUMBER_BAD + ["3"],
                "rpm": NUMBER_BAD + ["0", "201", "1e-400"], "diameter_m": NUMBER_BAD + ["0", "11"]}
MEASUREMENT_FIELDS = {"rpm": NUMBER_BAD + ["0", "201"], "aor_deg": NUMBER_BAD + ["91"],
                      "aor_sd_deg": NUMBER_BAD + ["0", "46"]}
ELEMENT_BAD = ["5", '"x"', "[]", "null", "true", "[{}]"]  # where an object must be
GRID_BAD = ['"x"', '"0.5"', "[]", "null", "true", "[{}]"]  # where a number must be
UNKNOWN_KEYS = ["x", "unknown_field", "Preset", "mu_s ", " rpm", "rpm\\u0000", "__proto__",
                "constructor", "\\u00e9", "\\ud83d\\ude42", "a" * 300, "", "$where", "mu-s"]
# Text-level breakages of a JSON document: each leaves text no JSON parser accepts.
BAD_UTF8_BYTES = [b"\xff", b"\xfe", b"\xc0\xae", b"\xed\xa0\x80", b"\xc3", b"\x80",
                  b"\xf4\x90\x80\x80", b"\xe2\x82"]
BAD_NUMBER_LITERALS = ["NaN", "Infinity", "-Infinity", "nan", "01", "1.", ".5", "+1", "0x10", "1e",
                       "--1", "1_000", "1e+"]

# CSV cells no numeric column accepts, and per-column values outside the results import's ranges.
BAD_CELLS = [b"abc", b"nan", b"NaN", b"inf", b"-inf", b"Infinity", b"1e309", b"-1e309", b"",
             b"0x10", b"1.2.3", b"1e", b"--1", b"null", b"\xd9\xa1\xd9\xa2", b"1\x000", b"\xff",
             b"\xc0\xae", b"5 5", b"\xef\xbc\x95"]
RESULT_OUT = {"rpm": [b"0", b"-5", b"201", b"1e6"], "froude": [b"0", b"1", b"-0.1", b"2"],
              "mu_s": [b"-1", b"11"], "mu_r": [b"-1", b"11"],
              "aor_deg": [b"0", b"90", b"95", b"-1"], "aor_sd_deg": [b"0", b"-1", b"91"],
              "drum_diameter_m": [b"0", b"-1", b"11"]}


class Raw(str):
    """JSON text placed into a document as it is."""


def dump(value):
    """JSON text of a document that may hold Raw parts."""
    if isinstance(value, Raw):
        return str(value)
    if isinstance(value, dict):
        return "{" + ",".join(f"{key_text(k)}:{dump(v)}" for k, v in value.items()) + "}"
    if isinstance(value, list):
        return "[" + ",".join(dump(v) for v in value) + "]"
    return json.dumps(value)


def key_text(key):
    """A Raw key is JSON string content as it is (escapes included)."""
    return f'"{key}"' if isinstance(key, Raw) else json.dumps(key)


@dataclasses.dataclass
class Body:
    """A plausible JSON body and the parts of it that poisons may break."""
    doc: dict
    objects: list  # (object, {field: bad values}): objects that refuse unknown keys
    arrays: list  # (array, bad elements)


class Generator:
    """Hostile requests from a seeded random source; request i is the same for the same seed."""

    def __init__(self, seed):
        self.rng = random.Random(seed)
        self.kinds = [(20, self.target), (15, self.query), (22, self.json), (12, self.csv),
                      (6, self.bad_id), (5, self.method), (12, self.malformed), (4, self.non_http),
                      (4, self.predict)]

    def case(self, i):
        weights, makers = zip(*self.kinds)
        c = self.rng.choices(makers, weights)[0]()
        c.label = f"gen #{i}: {c.label}"
        return c

    # helpers

    def pick(self, seq):
        return self.rng.choice(seq)

    def odd_headers(self):
        return [self.pick(ODD_HEADERS)] if self.rng.random() < 0.15 else []

    def insert(self, text, piece, lo=1):
        at = self.rng.randint(lo, len(text))
        return text[:at] + piece + text[at:]

    def route_path(self, pattern):
        return pattern.replace("{id}", self.pick(["1", "2", "123"]))

    def unrouted(self):
        """A target no route matches."""
        return self.pick(["/v1/nosuch", "/v1/health/x", "/v1/jobs/1/x", "/v1/predictx", "/x",
                          "/v2/health", "/v1/jobs/abc/series"]) + f"-{self.rng.randrange(10**6)}"

    def uniform(self, lo, hi, log=False):
        v = math.exp(self.rng.uniform(math.log(lo), math.log(hi))) if log else \
            self.rng.uniform(lo, hi)
        return float(f"{min(max(v, lo), hi):.6g}")

    # well-formed HTTP, refused by the service

    def target(self):
        """A route's path made unroutable or malformed; any method."""
        path = self.route_path(self.pick(list(ROUTES)))
        how = self.pick(["percent", "bad_utf8", "bad_escape", "odd_unicode", "traversal", "long",
                         "segments", "crlf"])
        if how == "percent":
            for _ in range(self.rng.randint(1, 4)):
                byte = self.pick([b for b in range(256) if b not in ROUTE_BYTES])
                path = self.insert(path, f"%{byte:02X}")
        elif how == "bad_utf8":
            path = self.insert(path, self.pick(BAD_UTF8))
        elif how == "bad_escape":
            path = self.insert(path, self.pick(BAD_ESCAPES))
        elif how == "odd_unicode":
            path = self.insert(path, self.pick(ODD_UNICODE))
        elif how == "traversal":
            path = self.pick(TRAVERSALS)
        elif how == "long":
            path += "/" + "a" * self.rng.choice([1000, 8000, 15000, 20000])
        elif how == "segments":
            path += "/a" * self.rng.choice([100, 2000, 7000])
        else:
            path = self.insert(path, "%0D%0AX-Injected:%201")
        method = self.pick(["GET", "GET", "GET", "DELETE", "POST"])
        return Case(f"target/{how}", f"{method} {path[:100]}",
                    http_request(method, path, "{}" if method == "POST" else b"",
                                 "application/json" if method == "POST" else None))

    def query(self):
        """A query-checking GET route with at least one parameter it refuses."""
        route = self.pick(list(QUERY_ROUTES))
        params = QUERY_ROUTES[route]
        query = {n: GOOD_QUERY[n] for n in REQUIRED_QUERY.get(route, [])}
        for name in params:
            if self.rng.random() < 0.4:
                query[name] = GOOD_QUERY[name]
        how = self.pick(["unknown", "bad_value", "bad_value", "missing", "duplicate"])
        if how == "missing" and route not in REQUIRED_QUERY:
            how = "bad_value"
        pairs = list(query.items())
        if how == "unknown":
            pairs.insert(self.rng.randint(0, len(pairs)), (self.pick(UNKNOWN_NAMES), "1"))
        elif how == "bad_value":
            name = self.pick(list(params))
            query[name] = self.pick(params[name])
            pairs = list(query.items())
        elif how == "missing":
            query.pop(self.pick(REQUIRED_QUERY[route]))
            pairs = list(query.items())
        else:  # twice, both refused: whichever one a server keeps
            name = self.pick(list(params))
            pairs = [(k, v) for k, v in pairs if k != name]
            pairs += [(name, self.pick(params[name])), (name, self.pick(params[name]))]
        target = route + "?" + "&".join(f"{k}={v}" for k, v in pairs)
        return Case(f"query/{how}", f"GET {target[:120]}",
                    http_request("GET", target, headers=self.odd_headers()))

    def json_body(self, route):
        r, u = self.uniform, self.rng.random
        if route == "/v1/jobs":
            doc = {"preset": self.pick(PRESETS), "mu_s": r(0, 1), "mu_r": r(0, 0.5),
                   "rpm": r(1, 60)}
            if u() < 0.3:
                doc["force"] = u() < 0.5
            return Body(doc, [(doc, {**SPEC_FIELDS, "force": BOOL_BAD})], [])
        if route == "/v1/sweeps":
            base = {"mu_s": r(0, 1)} if u() < 0.5 else {}
            if u() < 0.5:
                grid = {"mu_s": [r(0, 1)], "mu_r": [r(0, 0.5)], "rpm": [r(1, 60)]}
                doc = {"preset": "tiny", "base": base, "grid": grid}
                arrays = [(grid["mu_s"], GRID_BAD + ["-1", "11", "1e9"]),
                          (grid["mu_r"], GRID_BAD + ["-1", "11"]),
                          (grid["rpm"], GRID_BAD + ["0", "-1", "1e-400", "1e9"])]
                objects = [(doc, {"base": ELEMENT_BAD, "grid": ELEMENT_BAD + ["{}"]}),
                           (grid, {k: ["[]", "5", '"x"', "{}"] for k in grid})]
            else:
                box = {"rpm_lo": r(1, 10), "rpm_hi": r(20, 60)}
                doc = {"preset": "tiny", "base": base, "design": self.pick(["sobol", "lhs"]),
                       "n": 2, "seed": self.rng.randrange(100), "box": box}
                arrays = []
                objects = [(doc, {"n": ["1.5", "0", "-1", "2001", "1e9", '"2"', "2.0",
                                        "99999999999999999999", "-9223372036854775809"],
                                  "seed": ["1.5", "-1", "1e30", '"1"', "99999999999999999999"],
                                  "design": ['"nope"', "5", '""', '"SOBOL"'],
                                  "box": ["5", "[]", '{"rpm_lo":50,"rpm_hi":10}']}),
                           (box, {"rpm_lo": NUMBER_BAD + ["0"], "rpm_hi": NUMBER_BAD + ["201"]})]
            return Body(doc, objects + [(base, BASE_FIELDS)], arrays)
        if route == "/v1/predict":
            points = [{"mu_s": r(0, 2), "mu_r": r(0, 2), "rpm": r(0.1, 200)}
                      for _ in range(self.rng.randint(1, 5))]
            doc = {"preset": self.pick(PRESETS), "points": points}
            return Body(doc, [(doc, {"preset": STRING_BAD, "points": ["5", '"x"', "{}", "true"]}),
                              (self.pick(points), POINT_FIELDS)], [(points, ELEMENT_BAD)])
        if route == "/v1/calibrate":
            ms = [{"rpm": r(1, 60), "aor_deg": r(20, 50), "aor_sd_deg": r(0.1, 2)}
                  for _ in range(self.rng.randint(1, 5))]
            doc = {"measurements": ms, "prior_mu_s": r(0.1, 1)}
            return Body(doc, [(doc, {"preset": STRING_BAD, "measurements": ["5", "[]", "{}"],
                                     "prior_mu_s": NUMBER_BAD + ["0", "2"],
                                     "drum_diameter_m": NUMBER_BAD + ["0", "11"]}),
                              (self.pick(ms), MEASUREMENT_FIELDS)], [(ms, ELEMENT_BAD)])
        if route == "/v1/model/extend":
            doc = {"dataset": "nosuch", "baseline": "refit"}
            return Body(doc, [(doc, {"dataset": ["5", "[]", "{}"], "baseline": STRING_BAD,
                                     "alpha": NUMBER_BAD + ["0.6"]})], [])
        rows = [{"rpm": r(1, 60), "mu_s": 0.8, "mu_r": 0.35, "aor_deg": r(20, 50)}
                for _ in range(self.rng.randint(1, 4))]
        doc = {"name": f"hostile-{self.rng.randrange(10**9)}", "rows": rows}
        return Body(doc, [(doc, {"name": ["5", '""', "[]", "{}", "true"],
                                 "rows": ["5", "[]", '"x"', "{}", "[5]", "[[1]]"],
                                 "mu_s": NUMBER_BAD, "drum_diameter_m": NUMBER_BAD + ["0"]})],
                    [(rows, ["5", '"x"', "[]", "null", '{"rpm":1}'])])

    def json(self):
        """A POST body for a JSON route, with one to three poisons, each enough to refuse it."""
        route = self.pick(["/v1/jobs", "/v1/sweeps", "/v1/predict", "/v1/calibrate",
                           "/v1/model/extend", "/v1/measurements"])
        body = self.json_body(route)
        semantic = {"unknown_key": 3, "bad_field": 5, "deep_value": 1, "not_object": 1, "huge": 0.3}
        textual = ["truncate", "bad_utf8", "control_char", "lone_surrogate", "bad_escape",
                   "trailing", "leading", "bad_number", "comment", "single_quotes",
                   "missing_comma", "trailing_comma", "empty"]
        if body.arrays:
            semantic["bad_element"] = 2
        # Each poison alone makes the body invalid. Several semantic ones may combine (the one
        # replacing the whole document last), textual ones not: two could repair each other.
        poisons = self.rng.choices(list(semantic), list(semantic.values()),
                                   k=self.rng.choice([0, 1, 1, 2]))
        poisons.sort(key=lambda p: p == "not_object")
        if not poisons or self.rng.random() < 0.3:
            poisons.append(self.pick(textual))
        for p in poisons:
            if p in semantic:
                self.poison_doc(body, route, p)
        text = dump(body.doc)
        if poisons[-1] in textual:
            text = self.poison_text(text, poisons[-1])
        data = text.encode("utf-8", "surrogateescape")
        ctype = self.pick(["application/json"] * 6 + [None, "text/plain", "application/x-www-form-"
                          "urlencoded", "application/json; charset=utf-8"])
        return Case(f"json/{poisons[0]}", f"POST {route} ({'+'.join(poisons)})",
                    http_request("POST", route, data, ctype, self.odd_headers()))

    def poison_doc(self, body, route, poison):
        obj, fields = self.pick(body.objects)
        if poison == "unknown_key":
            obj[Raw(self.pick(UNKNOWN_KEYS))] = Raw(self.pick(["1", '"x"', "null", "{}", "[]"]))
        elif poison == "bad_field":
            name = self.pick(list(fields))
            obj[name] = Raw(self.pick(fields[name]))
        elif poison == "deep_value":
            depth = self.pick([33, 64, 257, 1000, 10000, 100000, 200000])
            deep = ("[" * depth + "]" * depth if self.rng.random() < 0.7
                    else '{"a":' * depth + "1" + "}" * depth)
            obj[self.pick(list(fields) + ["x"])] = Raw(deep)
        elif poison == "not_object":
            body.doc = Raw(self.pick(["[" + dump(body.doc) + "]", "1", '"x"', "null", "true",
                                      "[]", '"' + "{}" + '"']))
            body.objects, body.arrays = [({}, {"x": ["1"]})], []  # nothing left to poison
        elif poison == "huge" and route in ("/v1/predict", "/v1/calibrate"):
            key = "points" if route == "/v1/predict" else "measurements"
            one = ('{"mu_s":0.5,"mu_r":0.1,"rpm":20}' if key == "points"
                   else '{"rpm":20,"aor_deg":38}')
            body.doc[key] = Raw("[" + ",".join([one] * 10001) + "]")
        elif poison == "huge" and route == "/v1/sweeps" and "grid" in body.doc:
            body.doc["grid"] = {"mu_s": [0.1 + i / 100 for i in range(50)],
                                "mu_r": [i / 100 for i in range(41)], "rpm": [10]}
        elif poison == "huge":
            body.doc[Raw("x" * self.rng.choice([10**4, 10**5, 10**6]))] = 1
        elif poison == "bad_element" and body.arrays:
            array, bad = self.pick(body.arrays)
            array[self.rng.randrange(len(array))] = Raw(self.pick(bad))

    def poison_text(self, text, poison):
        quotes = [i for i, c in enumerate(text) if c == '"'] or [0]
        after_quote = self.pick(quotes) + 1
        if poison == "truncate":
            return text[:self.rng.randrange(len(text))]
        if poison == "bad_utf8":
            return text[:after_quote] + self.pick(BAD_UTF8_BYTES).decode(
                "utf-8", "surrogateescape") + text[after_quote:]
        if poison == "control_char":
            return text[:after_quote] + self.pick(["\x00", "\x01", "\x0b", "\x0c", "\x1f"]) + \
                text[after_quote:]
        if poison == "lone_surrogate":
            return text[:after_quote] + self.pick(["\\ud800", "\\udc00", "\\udbff x"]) + \
                text[after_quote:]
        if poison == "bad_escape":
            return text[:after_quote] + self.pick(["\\x41", "\\u12Z", "\\q", "\\u+041"]) + \
                text[after_quote:]
        if poison == "trailing":
            return text + self.pick([" x", "}", "{}", ",", "\x00", '\x00{"x":1}', "]", " 1",
                                     "\udcff"])
        if poison == "leading":
            return self.pick(["x", "\ufeff\ufeff", ")]}'", "\x00", ",", "\udcff"]) + text
        if poison == "bad_number":
            m = list(re.finditer(r"(?<=[:\[,])-?\d[\d.eE+-]*", text))
            if m:
                hit = self.pick(m)
                return text[:hit.start()] + self.pick(BAD_NUMBER_LITERALS) + text[hit.end():]
            return text + " NaN"
        if poison == "comment":  # after the first character, so never inside a string
            return text[:1] + self.pick(["/*x*/", "//x\n", "#x\n"]) + text[1:]
        if poison == "single_quotes":
            return text.replace('"', "'") if '"' in text else "'" + text + "'"
        if poison == "missing_comma":
            return text.replace(",", " ", 1) if "," in text else text.replace(":", " ", 1) + "{"
        if poison == "trailing_comma":
            return text[:-1] + ",}" if text.endswith("}") else text + ","
        return self.pick(["", " ", "\r\n", "\t"])  # empty

    def csv(self):
        """A CSV for the results import or a measured dataset, with at least one poison."""
        r = self.uniform
        importing = self.rng.random() < 0.6
        speed = "froude" if self.rng.random() < 0.2 else "rpm"
        cols = [speed, "mu_s", "mu_r", "aor_deg"]
        cols += [c for c in ("aor_sd_deg", "drum_diameter_m", "humidity_pct")
                 if self.rng.random() < 0.4]
        self.rng.shuffle(cols)
        gen = {"rpm": lambda: r(1, 60), "froude": lambda: r(0.01, 0.5), "mu_s": lambda: r(0, 2),
               "mu_r": lambda: r(0, 1), "aor_deg": lambda: r(10, 60),
               "aor_sd_deg": lambda: r(0.1, 3), "drum_diameter_m": lambda: r(0.05, 1),
               "humidity_pct": lambda: r(20, 80)}
        rows = [[str(gen[c]()).encode() for c in cols] for _ in range(self.rng.randint(2, 4))]
        header = [c.encode() for c in cols]
        required = [speed, "mu_s", "mu_r", "aor_deg"]
        hows = ["bad_cell", "bad_cell", "missing_column", "header_only", "empty", "ragged",
                "open_quote", "duplicate_column", "empty_column_name", "bad_header_bytes",
                "mixed_column", "garbage", "bad_query"]
        if importing:
            hows.append("out_of_range")
        how = self.pick(hows)
        col = cols.index(self.pick(required))
        row = self.rng.randrange(len(rows))
        data = None
        if how == "bad_cell":
            rows[row][col] = self.pick(BAD_CELLS)
        elif how == "out_of_range":
            name = self.pick([c for c in cols if c in RESULT_OUT])
            rows[row][cols.index(name)] = self.pick(RESULT_OUT[name])
        elif how == "missing_column":
            del header[col]
            for rw in rows:
                del rw[col]
        elif how == "header_only":
            rows = []
        elif how == "empty":
            data = self.pick([b"", b"\n", b"\r\n\r\n", b" , \n"])
        elif how == "ragged":
            if self.rng.random() < 0.5:
                rows[row].append(b"1")
            else:
                rows[row].pop()
        elif how == "open_quote":
            rows[row][col] = b'"' + rows[row][col]
        elif how == "duplicate_column":
            header.append(header[col])
            for rw in rows:
                rw.append(rw[col])
        elif how == "empty_column_name":
            header.insert(0, b"")
            for rw in rows:
                rw.insert(0, b"1")
        elif how == "bad_header_bytes":
            header[col] = self.pick(BAD_UTF8_BYTES) + header[col]
        elif how == "mixed_column":
            header.append(b"lot")
            for i, rw in enumerate(rows):
                rw.append(b"7" if i == 0 else b"abc")
        elif how == "garbage":
            data = self.rng.randbytes(self.rng.randint(1, 2000))
        if data is None:
            eol = self.pick([b"\n", b"\r\n"])
            data = eol.join(b",".join(line) for line in [header] + rows) + eol
        if importing:
            query = {"preset": self.pick(PRESETS), "source": "hostile"}
            bad = {"preset": ["", "big", "TINY", "%FF"],
                   "source": ["", "a" * 65, "%FF", "%C0%AE", "%ED%A0%80"]}
            route = "/v1/results/import"
        else:
            query = {"name": f"hostile-{self.rng.randrange(10**9)}"}
            bad = {"name": ["", "%FF", "%C3", "%F4%90%80%80"]}
            route = "/v1/measurements"
        if how == "bad_query":
            pick = self.rng.random()
            if pick < 0.3:  # the required parameter missing
                query.pop("preset" if importing else "name")
            elif pick < 0.6:
                query[self.pick(UNKNOWN_NAMES)] = "1"
            else:
                name = self.pick(list(bad))
                query[name] = self.pick(bad[name])
        target = route + ("?" + "&".join(f"{k}={v}" for k, v in query.items()) if query else "")
        ctype = self.pick(["text/csv", "text/csv", "text/csv; charset=utf-8"])
        return Case(f"csv/{how}", f"POST {target[:100]} (CSV, {how})",
                    http_request("POST", target, data, ctype, self.odd_headers()))

    def bad_id(self):
        """A job or sweep path whose id names nothing."""
        pid = self.pick(BAD_IDS + [str(self.rng.randrange(10**12, 2**63))])
        method, pattern = self.pick([("GET", "/v1/jobs/{id}"), ("GET", "/v1/jobs/{id}/series"),
                                     ("DELETE", "/v1/jobs/{id}"), ("GET", "/v1/sweeps/{id}")])
        target = pattern.replace("{id}", pid)
        accept = self.pick([(), (), ("Accept: text/csv",)])
        return Case("id", f"{method} {target[:100]}", http_request(method, target,
                                                                    headers=accept))

    def method(self):
        """A method a route does not answer."""
        pattern = self.pick(list(ROUTES))
        method = self.pick([m for m in OTHER_METHODS if m not in ROUTES[pattern]])
        path = self.route_path(pattern)
        body = self.pick([b"", b"{}", b"x" * 100])
        return Case("method", f"{method} {path}", http_request(method, path, body))

    # malformed HTTP and non-HTTP bytes: a 4xx JSON answer or a closed connection

    def malformed(self):
        t = self.unrouted().encode()
        host = b"Host: 127.0.0.1\r\n"
        how = self.pick(["version", "request_line", "raw_target", "crlf", "header", "length",
                         "chunked", "truncated", "form"])
        if how == "version":
            v = self.pick([b"HTTP/1.x", b"HTTP/2", b"HTTP/", b"HTTPS/1.1", b"http/1.1",
                           b"HTTP/1.1.1", b"HTTP/01.1", b"HTTP/1.1 x", b"", b"HTTP/9.9",
                           b"HTTP/0.9", b"HTTP/1,1", b"HTTP/1.1\x00", b"HTTP/3.0", b"HTTP/1.10"])
            data = b"GET " + t + b" " + v + b"\r\n" + host + b"\r\n"
        elif how == "request_line":  # @ stands for the target
            data = self.pick([b"GET\r\n", b"GET  @ HTTP/1.1\r\n", b"GET\t@\tHTTP/1.1\r\n",
                              b" GET @ HTTP/1.1\r\n", b"GET @  HTTP/1.1\r\n", b"G(T @ HTTP/1.1\r\n",
                              b"GET @ HTTP/1.1 extra\r\n", b"\r\nGET @ HTTP/1.1\r\n",
                              b"GET @ HTTP/1.1\n", b"GET @\rHTTP/1.1\r\n", b"@ HTTP/1.1\r\n",
                              b"GET", b"GET @", b"\x00GET @ HTTP/1.1\r\n", b"GET\x00@ HTTP/1.1\r\n",
                              b"GET @ HTTP/1.1\r\r\n"]).replace(b"@", t) + host + b"\r\n"
        elif how == "raw_target":  # raw bytes inside a route's path (never '?', '#' or '%')
            path = self.route_path(self.pick([p for p in ROUTES if p != "/"])).encode()
            for _ in range(self.rng.randint(1, 3)):
                byte = self.pick([0, 1, 9, 11, 12, 13, 10, 32, 127, 34, 60, 92, 94, 96, 124,
                                  128, 192, 254, 255, self.rng.randrange(128, 256)])
                at = self.rng.randint(1, len(path) - 1)
                path = path[:at] + bytes([byte]) + path[at:]
            data = b"GET " + path + b" HTTP/1.1\r\n" + host + b"\r\n"
        elif how == "crlf":
            line = b"GET " + t + b" HTTP/1.1\r\n" + host
            data = self.pick([b"GET " + t + b"\r\nX-Injected: 1\r\n HTTP/1.1\r\n" + host + b"\r\n",
                              line + b"X-A: a\r\nX-Injected: 1\r\n\r\n",
                              line + b"X-A: a\nX-Injected: 1\r\n\r\n",
                              line + b"X-A: a\rX-Injected: 1\r\n\r\n"])
        elif how == "header":
            bad = self.pick([b"NoColon", b"Bad Header: x", b"Bad-Header : x", b": empty-name",
                             b"X(y): z", b"X-Nul: a\x00b", b"X-Ctl: a\x01b", b" folded: line",
                             b"\tfolded", b"X-Cr: a\rb", b"X-Long: " + b"a" * 20000,
                             b"\r\n".join(b"X-N%d: v" % i for i in range(2000)),
                             b"Host: other", b"Content-Type: \xff\xfe", b"X\xff: v",
                             b"Connection: close, \x00", b"Expect: 100-continue"])
            data = b"GET " + t + b" HTTP/1.1\r\n" + host + bad + b"\r\n\r\n"
        elif how == "length":
            cl = self.pick([b"Content-Length: 5\r\nContent-Length: 6", b"Content-Length: abc",
                            b"Content-Length: -1", b"Content-Length: +5", b"Content-Length: 5 5",
                            b"Content-Length: 0x5", b"Content-Length: 99999999999999999999999",
                            b"Content-Length: 2000000", b"Content-Length: 100",
                            b"Content-Length: 1", b"Content-Length: 5, 5", b"Content-Length:",
                            b"Content-Length: 5\r\nTransfer-Encoding: chunked"])
            data = b"POST " + t + b" HTTP/1.1\r\n" + host + cl + b"\r\n\r\nhello"
        elif how == "chunked":
            te = self.pick([b"chunked", b"chunked, chunked", b"xchunked", b"gzip",
                            b"chunked\r\nTransfer-Encoding: identity", b"identity, chunked",
                            b"chunked\r\nContent-Length: 3"])
            chunks = self.pick([b"zz\r\nhello\r\n0\r\n\r\n", b"-5\r\nhello\r\n0\r\n\r\n",
                                b"5\r\nhello\r\n", b"ffffffffffffffffffff\r\nx\r\n0\r\n\r\n",
                                b"5;e=\x00\r\nhello\r\n0\r\n\r\n", b"5\r\nhelloXX0\r\n\r\n",
                                b"5\r\nhel\r\n0\r\n\r\n", b"0x5\r\nhello\r\n0\r\n\r\n", b"\r\n\r\n",
                                b"5 \r\nhello\r\n0\r\n\r\n", b"100000000\r\nx",
                                b"0\r\nX-T: \x00\r\n\r\n", b"5\nhello\n0\n\n"])
            data = b"POST " + t + b" HTTP/1.1\r\n" + host + b"Transfer-Encoding: " + te + \
                b"\r\n\r\n" + chunks
        elif how == "truncated":
            full = http_request("POST", t, b'{"preset":"tiny"}', "application/json")
            data = full[:self.rng.randrange(1, full.index(b"\r\n\r\n") + 2)]
        else:
            data = self.pick([b"GET http://127.0.0.1" + t + b" HTTP/1.1\r\n",
                              b"GET 127.0.0.1:80 HTTP/1.1\r\n", b"OPTIONS * HTTP/1.1\r\n",
                              b"GET ?x=1 HTTP/1.1\r\n", b"GET x" + t + b" HTTP/1.1\r\n",
                              b"CONNECT 127.0.0.1:22 HTTP/1.1\r\n"]) + host + b"\r\n"
        return Case(f"malformed/{how}", f"malformed HTTP ({how})", data, "error_or_close")

    def non_http(self):
        how = self.pick(["random", "printable", "tls", "h2", "ssh", "zeros", "ff", "newlines",
                         "other_protocol"])
        n = self.rng.randint(1, 4096)
        data = {
            "random": lambda: self.rng.randbytes(n),
            "printable": lambda: bytes(self.rng.choice(range(32, 127)) for _ in range(n)),
            "tls": lambda: bytes.fromhex("16030100a5010000a10303") + self.rng.randbytes(200),
            "h2": lambda: b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n\x00\x00\x00\x04\x00\x00\x00\x00\x00",
            "ssh": lambda: b"SSH-2.0-OpenSSH_9.2p1 Debian-2\r\n",
            "zeros": lambda: b"\x00" * n,
            "ff": lambda: b"\xff" * n,
            "newlines": lambda: b"\r\n" * (n // 2 + 1),
            "other_protocol": lambda: self.pick([b"EHLO x\r\n", b"*1\r\n$4\r\nPING\r\n",
                                                 b"\x05\x01\x00", b"stats\r\n"]),
        }[how]()
        return Case(f"non-http/{how}", f"non-HTTP bytes ({how}, {len(data)} bytes)", data,
                    "error_or_close")

    # in-range predictions: 200 with a physical AoR, or a 4xx

    def predict(self):
        def point():
            p = {"mu_s": self.uniform(0, 2), "mu_r": self.uniform(0, 2),
                 "rpm": self.uniform(0.1, 200, log=True)}
            if self.rng.random() < 0.5:
                p["diameter_m"] = self.uniform(0.01, 10, log=True)
            return p
        preset = self.pick(PRESETS)
        if self.rng.random() < 0.7:
            target = "/v1/predict?" + "&".join(f"{k}={v}" for k, v in point().items()) + \
                f"&preset={preset}"
            return Case("predict", f"GET {target}", http_request("GET", target), "predict")
        body = json.dumps({"preset": preset,
                           "points": [point() for _ in range(self.rng.randint(1, 20))]})
        return Case("predict", f"POST /v1/predict ({body[:80]}...)",
                    http_request("POST", "/v1/predict", body, "application/json"), "predict")


# --- the server process -------------------------------------------------------------------------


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


# --- the test -----------------------------------------------------------------------------------


@dataclasses.dataclass
class Violation:
    kind: str
    case: Case
    detail: str
    answer: str = ""


class HostileTest:
    def __init__(self, args, server):
        self.args, self.server = args, server
        self.violations = []
        self.statuses = collections.Counter()
        self.history = collections.deque(maxlen=6)  # (case, answer) of the newest requests
        self.sent = self.generated = self.crashes = self.health_checks = 0
        self.slowest_health = 0.0
        self.slowest = (0.0, "")
        self.legit_id, self.legit_posted = None, 0.0
        self.strays = False  # some POST was accepted: cancel the jobs it may have queued
        self.phase_times = {}
        self.issue_answers = []  # (case, answer or None)

    def violation(self, kind, case, detail, answer=None):
        self.violations.append(Violation(kind, case, detail, answer.summary() if answer else ""))

    # sending, with crash detection

    def exchange(self, case):
        """Sends one case; after a crash records it and restarts the server, and sends the case
        once more if it never reached the server. Returns the answer, or None when the server
        died of it."""
        for _ in range(2):
            answer = exchange(self.server.port, case.data, self.args.timeout_s)
            self.history.append((case, answer))
            # A crash shows as a connection closed without an answer, or refused when it came
            # after an answer: give the process a moment to end then.
            grace = 1.0 if answer.outcome == "refused" or (
                answer.outcome != "answered" and case.expect != "error_or_close") else 0.0
            if not self.server.dead(grace):
                return answer
            self.record_crash()
            self.server.start()
            self.history.clear()
            if answer.outcome != "refused":
                return None
        return None

    def record_crash(self):
        """A crash violation, blamed on the newest request that reached the server."""
        self.crashes += 1
        sent = [(c, a) for c, a in self.history if a.outcome != "refused"] or list(self.history)
        case = sent[-1][0]
        recent = "\n".join(f"      {c.label[:60]}: {clip(c.data, 100)} -> {a.summary()[:60]}"
                           for c, a in self.history)
        ended = exit_text(self.server.proc.returncode)
        self.violation("crash", case, f"the server ended with {ended} during or after this request"
                       f" (start {self.server.starts}); log tail:\n{indent(self.server.tail())}\n"
                       f"    the last requests sent:\n{recent}")

    def send(self, case):
        """Sends one case and judges its answer; returns the answer (None: the server died)."""
        answer = self.exchange(case)
        self.sent += 1
        if answer is None:
            self.statuses["crash"] += 1
            return None
        self.statuses[str(answer.status or answer.outcome)] += 1
        if answer.seconds > self.slowest[0]:
            self.slowest = (answer.seconds, case.label)
        for kind, detail in judge(case, answer):
            self.violation(kind, case, detail, answer)
        if answer.status and answer.status < 300 and case.data.startswith(b"POST"):
            self.strays = True
        return answer

    def fetch_json(self, target, what):
        """(case, answer, the JSON object of a 200 answer or None)."""
        case = Case("check", f"GET {target} ({what})", http_request("GET", target))
        answer = self.exchange(case)
        try:
            doc = strict_json(answer.body) if answer and answer.status == 200 else None
        except ValueError:
            doc = None
        return case, answer, doc if isinstance(doc, dict) else None

    def get_json(self, target, what):
        """The JSON object GET target answers with 200; else None, and a violation."""
        case, answer, doc = self.fetch_json(target, what)
        if doc is None and answer is not None:
            self.violation("listing", case, f"GET {target} does not answer 200 with a JSON object",
                           answer)
        return doc

    # checks

    def check_health(self):
        case = Case("health", "GET /v1/health", http_request("GET", "/v1/health"))
        answer = self.exchange(case)
        self.health_checks += 1
        if answer is None:
            return
        self.slowest_health = max(self.slowest_health, answer.seconds)
        try:
            ok = answer.status == 200 and strict_json(answer.body).get("status") == "ok"
        except ValueError:
            ok = False
        if not ok or answer.seconds > self.args.health_limit_s:
            self.violation("health", case, f"after {self.sent} requests: not 200 "
                           f"{{'status':'ok'}} within {self.args.health_limit_s} s", answer)
        if self.strays:
            self.cancel_strays()

    def check_store(self, when):
        """The listings answer, and nothing a refused request carried was stored."""
        results = self.get_json("/v1/results?limit=100000", when)
        if results is not None:
            imported = [r for r in results.get("results", []) if isinstance(r, dict)
                        and not str(r.get("source", "")).startswith("engine")]
            if imported:
                self.violation("stored", Case("check", f"GET /v1/results ({when})", b""),
                               f"{len(imported)} imported result(s) stored although every import "
                               f"sent was invalid; sources: "
                               f"{sorted({repr(r.get('source')) for r in imported})[:5]}")
        datasets = self.get_json("/v1/measurements", when)
        if datasets is not None and datasets.get("datasets"):
            names = [d.get("name") for d in datasets["datasets"]]
            self.violation("stored", Case("check", f"GET /v1/measurements ({when})", b""),
                           f"{len(names)} dataset(s) stored although every one sent was invalid: "
                           f"{names[:5]!r}")
        self.get_json("/v1/model/versions", when)

    def cancel_strays(self):
        """Cancels the jobs that accepted invalid requests queued, so they do not load the run."""
        self.strays = False
        for status in ("queued", "running"):
            doc = self.get_json(f"/v1/jobs?status={status}&limit=1000", "stray jobs") or {}
            for job in doc.get("jobs", []):
                if job.get("id") != self.legit_id:
                    exchange(self.server.port, http_request("DELETE", f"/v1/jobs/{job['id']}"),
                             self.args.timeout_s)

    def post_legit_job(self):
        answer = exchange(self.server.port, http_request("POST", "/v1/jobs", LEGIT_JOB,
                                                         "application/json"), self.args.timeout_s)
        try:
            self.legit_id = strict_json(answer.body)["id"]
        except (ValueError, KeyError, TypeError):
            raise SetupError(f"POST /v1/jobs {LEGIT_JOB!r}: {answer.summary()}") from None
        self.legit_posted = time.monotonic()

    def wait_legit_job(self):
        case = Case("job", f"the legitimate job {self.legit_id}", LEGIT_JOB)
        deadline = self.legit_posted + self.args.job_timeout_s
        job = {}
        while time.monotonic() < deadline:
            job = self.fetch_json(f"/v1/jobs/{self.legit_id}", "the legitimate job")[2] or job
            if job.get("status") in ("done", "failed", "cancelled"):
                break
            time.sleep(1)
        self.phase_times["legit job"] = time.monotonic() - self.legit_posted
        if job.get("status") != "done":
            self.violation("legit job", case, f"status {job.get('status')!r} after "
                           f"{self.phase_times['legit job']:.0f} s (attempts "
                           f"{job.get('attempts')}, error {job.get('error')!r})")

    # the run

    def run(self):
        started = time.monotonic()
        self.post_legit_job()
        self.issue_answers = [(case, self.send(case)) for case in issue_cases()]
        self.check_health()
        self.check_store("after the issue's requests")
        self.cancel_strays()
        self.phase_times["issue's requests"] = time.monotonic() - started

        started = time.monotonic()
        gen = Generator(self.args.seed)
        for i in range(self.args.count):
            if time.monotonic() - started > self.args.budget_s:
                print(f"hostile_requests: time budget of {self.args.budget_s} s spent after "
                      f"{i} generated requests", file=sys.stderr)
                break
            if self.crashes >= self.args.max_crashes:
                print(f"hostile_requests: {self.crashes} crashes; the generated phase stops "
                      f"after {i} requests", file=sys.stderr)
                break
            self.send(gen.case(i))
            self.generated += 1
            if self.generated % self.args.health_every == 0:
                self.check_health()
        self.check_health()
        self.phase_times["generated requests"] = time.monotonic() - started
        if self.generated < self.args.count:
            self.violation("incomplete", Case("run", "the generated phase", b""),
                           f"only {self.generated} of {self.args.count} generated requests sent")

        self.check_store("at the end")
        self.cancel_strays()
        self.wait_legit_job()
        code = self.server.stop()
        if code != 0:
            self.violation("exit code", Case("run", "SIGTERM at the end", b""),
                           f"repose serve ended with {exit_text(code)}, not exit code 0; log "
                           f"tail:\n{indent(self.server.tail())}")

    def report(self, wall):
        print(f"hostile_requests: seed {self.args.seed}, {self.sent} requests "
              f"({self.generated} generated) in {wall:.1f} s; server started "
              f"{self.server.starts} time(s), {self.crashes} crash(es)")
        print("  phases: " + ", ".join(f"{k} {v:.1f} s" for k, v in self.phase_times.items()))
        print("  answers: " + ", ".join(f"{k}: {v}" for k, v in sorted(self.statuses.items())))
        print(f"  health: {self.health_checks} checks, slowest {self.slowest_health * 1e3:.1f} ms;"
              f" slowest request {self.slowest[0] * 1e3:.1f} ms ({self.slowest[1][:80]})")
        print("  issue 12's requests:")
        for case, answer in self.issue_answers:
            print(f"    {case.group} {case.label[:76]:76} -> {short(answer)}")
        if not self.violations:
            print("hostile_requests: no violations")
            return
        groups = collections.OrderedDict()
        for v in self.violations:
            groups.setdefault((v.kind, v.case.group), []).append(v)
        print(f"hostile_requests: {len(self.violations)} violation(s), by kind and request group:")
        for (kind, group), vs in groups.items():
            print(f"  {kind:22} {group:28} {len(vs):5}  e.g. {vs[0].case.label[:90]}")
        if self.args.show:
            print(f"the first {min(self.args.show, len(self.violations))}:")
        for n, v in enumerate(self.violations[:self.args.show], 1):
            print(f"{n:3}. [{v.kind}] {v.case.label}")
            if v.case.data:
                print(f"     request: {clip(v.case.data, 600)}")
            print(f"     {v.detail}")
            if v.answer and v.answer not in v.detail:
                print(f"     answer: {v.answer}")


def short(answer):
    """Status and error code of an answer, in a few words."""
    if answer is None:
        return "the server died"
    if answer.outcome != "answered":
        return answer.outcome
    try:
        return f"{answer.status} {strict_json(answer.body)['error']['code']}"
    except (ValueError, KeyError, TypeError):
        return f"{answer.status} {clip(answer.body, 40)}"


def indent(text, prefix="      | "):
    return "\n".join(prefix + line for line in text.splitlines())


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("binary", help="the repose executable")
    p.add_argument("--seed", type=int, default=12, help="seed of the generated requests")
    p.add_argument("--count", type=int, default=20000, help="generated requests to send")
    p.add_argument("--budget-s", type=float, default=150, help="time limit of the generated phase")
    p.add_argument("--timeout-s", type=float, default=5, help="per-request answer timeout")
    p.add_argument("--health-every", type=int, default=200, help="requests between health checks")
    p.add_argument("--health-limit-s", type=float, default=1.0, help="health answer time limit")
    p.add_argument("--job-timeout-s", type=float, default=240,
                   help="time the legitimate job has to finish, from its POST")
    p.add_argument("--max-crashes", type=int, default=25,
                   help="crashes after which the generated phase stops")
    p.add_argument("--show", type=int, default=20, help="violations printed in full")
    args = p.parse_args()
    started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="repose-hostile-") as folder:
        server = Server(os.path.abspath(args.binary), folder)
        test = HostileTest(args, server)
        try:
            server.start()
            test.run()
        except SetupError as e:
            print(f"hostile_requests: cannot go on: {e}", file=sys.stderr)
            if not test.violations:
                return 2
        finally:
            server.kill()
        test.report(time.monotonic() - started)
    return 1 if test.violations else 0


if __name__ == "__main__":
    sys.exit(main())
