#!/usr/bin/env python3
"""Runs the README's curl session against a fresh `repose serve` and checks that what it prints
has the shape docs/service.md shows (the same lines; JSON lines with the same keys and kinds of
value, other lines the same text with numbers as N). With --write, puts the real output into
docs/service.md instead. Standard library only.

Usage: curl_session.py PATH/TO/repose [--write]"""
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BEGIN = "<!-- curl-session-output: begin -->"
END = "<!-- curl-session-output: end -->"
NUMBER = re.compile(r"-?\d+(\.\d+)?([eE][-+]?\d+)?")


def readme_block():
    text = (ROOT / "README.md").read_text()
    section = text[text.index("## A session with curl"):]
    start = section.index("```sh\n") + len("```sh\n")
    return section[start:section.index("```\n", start)]


def start_server(binary, state):
    log = open(state / "serve.log", "w+")
    proc = subprocess.Popen([binary, "serve", "--db", str(state / "repose.db"), "--port", "0"],
                            stdout=log, stderr=subprocess.STDOUT)
    deadline = time.time() + 30
    while time.time() < deadline:
        log.seek(0)
        found = re.search(r"listening on http://127\.0\.0\.1:(\d+)", log.read())
        if found:
            return proc, int(found.group(1))
        if proc.poll() is not None:
            break
        time.sleep(0.1)
    proc.kill()
    log.seek(0)
    sys.exit("curl session: the server did not start:\n" + log.read()[-2000:])


def shape(value):
    """The structure of a JSON value: keys and container kinds; numbers and null alike."""
    if isinstance(value, dict):
        return {k: shape(v) for k, v in value.items()}
    if isinstance(value, list):
        return ["list", shape(value[0]) if value else None]
    if isinstance(value, bool):
        return "bool"
    if isinstance(value, str):
        return "str"
    return "value"


def line_shape(line):
    try:
        return ("json", shape(json.loads(line)))
    except ValueError:
        return ("text", NUMBER.sub("N", line))


def recorded_output():
    text = (ROOT / "docs" / "service.md").read_text()
    inner = text[text.index(BEGIN) + len(BEGIN):text.index(END)]
    return inner.strip().strip("`").strip("\n").splitlines()


def write_output(lines):
    path = ROOT / "docs" / "service.md"
    text = path.read_text()
    head, tail = text[:text.index(BEGIN) + len(BEGIN)], text[text.index(END):]
    path.write_text(head + "\n```\n" + "\n".join(lines) + "\n```\n" + tail)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    binary, write = sys.argv[1], "--write" in sys.argv[2:]
    with tempfile.TemporaryDirectory() as tmp:
        proc, port = start_server(binary, Path(tmp))
        try:
            script = readme_block().replace("127.0.0.1:8080", f"127.0.0.1:{port}")
            run = subprocess.run(["bash", "-euo", "pipefail", "-c", script], capture_output=True,
                                 text=True, timeout=600)
        finally:
            proc.send_signal(signal.SIGTERM)
            code = proc.wait(timeout=30)
        if run.returncode != 0:
            sys.exit(f"curl session: the README block failed ({run.returncode}):\n{run.stderr}")
        if code != 0:
            sys.exit(f"curl session: repose serve exited with {code} after SIGTERM")
    lines = run.stdout.rstrip("\n").splitlines()
    if write:
        write_output(lines)
        print(f"curl session: wrote {len(lines)} lines into docs/service.md")
        return
    want = recorded_output()
    problems = []
    if len(lines) != len(want):
        problems.append(f"{len(lines)} lines printed, docs/service.md shows {len(want)}")
    for i, (got, shown) in enumerate(zip(lines, want), 1):
        if line_shape(got) != line_shape(shown):
            problems.append(f"line {i}:\n  printed: {got}\n  docs:    {shown}")
    if problems:
        sys.exit("curl session: the output differs from docs/service.md in shape\n" +
                 "\n".join(problems) + "\n(after a deliberate change: curl_session.py BINARY --write)")
    print(f"curl session: ok, {len(lines)} lines of the same shape as docs/service.md")


if __name__ == "__main__":
    main()
