#!/usr/bin/env python3
"""Reliability drills against the real `repose serve` binary (docs/reliability.md).

  kill9     10 x kill -9 at random moments during a 20-job tiny sweep, restart on the same file
  diskfull  the database on a full 4 MiB tmpfs (needs root): clear errors, no job stuck, recovery
  sigterm   SIGTERM under 20 concurrent clients: in-flight requests answered, running job requeued

Each drill runs in its own temporary directory; a result table is printed at the end and the exit
status is 1 when any check failed (the server log tail of a failed drill is printed as well).

  python3 bench/drills.py [--binary PATH] [--only kill9|diskfull|sigterm] [--seed N]
                          [--batch-points N]

The drills live in drills_kill9.py, drills_diskfull.py and drills_sigterm.py beside this file,
what they share (the server process, the result table) in drills_common.py.
"""

import argparse
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

from drills_common import Report, log
from drills_diskfull import drill_diskfull
from drills_kill9 import drill_kill9
from drills_sigterm import drill_sigterm

ROOT = Path(__file__).resolve().parent.parent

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
