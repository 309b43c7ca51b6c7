#!/usr/bin/env python3
"""A study survives a stop (issue 31, item 1): a tiny study is stopped halfway, its results CSV
(the export with its identity columns) is carried to a fresh database, and the study is resumed
there with bench/drum_study.py --plan --import. Checks that no finished run is run again, that
the run in flight at the stop is the only loss, and that the resumed study's results and fit
equal those of the same study run without a stop.

    study_resume_test.py REPOSE SOURCE_DIR
"""
import json
import re
import signal
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

# Seven points of the tiny preset over its friction and speed box, and one replicate fill.
PLAN = {
    "preset": "tiny",
    "base": {},
    "points": [{"mu_s": 0.15, "mu_r": 0.05, "rpm": 8}, {"mu_s": 0.9, "mu_r": 0.6, "rpm": 25},
               {"mu_s": 0.5, "mu_r": 0.3, "rpm": 15}, {"mu_s": 0.3, "mu_r": 0.8, "rpm": 30},
               {"mu_s": 0.7, "mu_r": 0.1, "rpm": 5}, {"mu_s": 0.1, "mu_r": 0.4, "rpm": 20},
               {"mu_s": 1.0, "mu_r": 0.2, "rpm": 12}],
    "replicates": [{"mu_s": 0.5, "mu_r": 0.3, "rpm": 15, "seed": 2}],
}
STOP_AFTER = 3  # runs done when the first study is stopped
MIN_FIT = 6


def fail(why):
    print("study_resume_test: FAIL: " + why)
    sys.exit(1)


def call(port, path, body=None, ctype="application/json", accept=None):
    headers = {"Content-Type": ctype}
    if accept:
        headers["Accept"] = accept
    req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", body, headers,
                                 method="POST" if body is not None else "GET")
    with urllib.request.urlopen(req, timeout=60) as r:
        data = r.read()
    return data.decode() if accept else json.loads(data)


def stopped_study(repose, state):
    """Runs the plan on one worker until STOP_AFTER runs are done, then stops the daemon with
    SIGTERM (its running job goes back to the queue: the one loss). Returns the exported CSV."""
    state.mkdir()
    log = open(state / "serve.log", "w")
    proc = subprocess.Popen([repose, "serve", "--db", str(state / "repose.db"), "--port", "0",
                             "--workers", "1", "--threads-per-job", "1", "--min-fit-results",
                             str(MIN_FIT)], stdout=log, stderr=subprocess.STDOUT)
    try:
        port = None
        for _ in range(300):
            found = re.findall(r"listening on http://127\.0\.0\.1:(\d+)",
                               (state / "serve.log").read_text())
            if found:
                port = int(found[-1])
                break
            time.sleep(0.1)
        if port is None:
            fail("the first daemon did not start")
        call(port, "/v1/sweeps", json.dumps({"preset": "tiny", "points": PLAN["points"]}).encode())
        for job in PLAN["replicates"]:
            call(port, "/v1/jobs", json.dumps(dict(job, preset="tiny")).encode())
        deadline = time.time() + 300
        while time.time() < deadline:
            jobs = call(port, "/v1/jobs?limit=100")["jobs"]
            if sum(j["status"] == "done" for j in jobs) >= STOP_AFTER:
                break
            time.sleep(0.2)
        csv = call(port, "/v1/results?preset=tiny", accept="text/csv")
    finally:
        proc.send_signal(signal.SIGTERM)
        proc.wait(60)
    return csv


def study(repose, source, state, plan, extra=()):
    """bench/drum_study.py on `state` to the end; returns (results rows by spec hash, model)."""
    subprocess.run([sys.executable, str(source / "bench/drum_study.py"), repose, str(state),
                    "--workers", "1", "--plan", str(plan), "--min-fit-results", str(MIN_FIT),
                    *extra], check=True, timeout=600)
    rows = rows_of((state / "results.csv").read_text())
    return rows, json.loads((state / "model.json").read_text())


def rows_of(csv):
    lines = csv.strip().split("\n")
    names = lines[0].split(",")
    rows = [dict(zip(names, line.split(","))) for line in lines[1:]]
    return {r["spec_hash"]: r for r in rows}


def main():
    repose, source = sys.argv[1], Path(sys.argv[2])
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        plan = tmp / "plan.json"
        plan.write_text(json.dumps(PLAN))
        total = len(PLAN["points"]) + len(PLAN["replicates"])

        committed = tmp / "committed.csv"  # what a stopped session leaves in the repository
        committed.write_text(stopped_study(repose, tmp / "first"))
        carried = rows_of(committed.read_text())
        if not STOP_AFTER <= len(carried) < total:
            fail(f"the stopped study exported {len(carried)} runs, not {STOP_AFTER}..{total - 1}")
        if any(not r["spec_hash"] or r["seed"] == "" for r in carried.values()):
            fail("an exported run lacks its identity: " + committed.read_text())

        resumed, resumed_model = study(repose, source, tmp / "resumed", plan,
                                       ("--import", str(committed)))
        whole, whole_model = study(repose, source, tmp / "whole", plan)

        imported = json.loads((tmp / "resumed" / "imported.json").read_text())
        if imported["restored_jobs"] != len(carried) or imported["not_restored"]:
            fail(f"the import restored {imported['restored_jobs']} of {len(carried)} runs: "
                 f"{imported}")
        # No finished run ran again: the resumed daemon's engine ran only the others.
        ran_again = [h for h, r in resumed.items() if r["source"] == "engine" and h in carried]
        ran_here = sum(r["source"] == "engine" for r in resumed.values())
        if ran_again or ran_here != total - len(carried):
            fail(f"the resumed study ran {ran_here} runs ({len(ran_again)} of them finished "
                 f"before the stop); {total - len(carried)} were missing")
        if set(resumed) != set(whole) or len(whole) != total:
            fail(f"the resumed study has {len(resumed)} runs, the whole one {len(whole)}")
        for h, r in whole.items():
            for col in ("rpm", "mu_s", "mu_r", "aor_deg", "aor_sd_deg", "seed", "engine_version"):
                if resumed[h][col] != r[col]:
                    fail(f"run {h}: {col} {resumed[h][col]} resumed, {r[col]} uninterrupted")
        if whole_model.get("version", 0) == 0 or not whole_model.get("coefficients"):
            fail(f"the uninterrupted study was never fitted: {whole_model}")
        for name, value in whole_model["coefficients"].items():
            other = resumed_model["coefficients"][name]
            if abs(other - value) > 1e-9 * max(1.0, abs(value)):
                fail(f"coefficient {name}: {other} resumed, {value} uninterrupted")
        print(f"study_resume_test: ok: stopped after {len(carried)} of {total} runs; the resumed "
              f"study restored {imported['restored_jobs']}, ran {ran_here}, and its {total} "
              f"results and fit ({', '.join(f'{k} {v:.6g}' for k, v in whole_model['coefficients'].items())}) "
              "equal the uninterrupted study's")


if __name__ == "__main__":
    main()
