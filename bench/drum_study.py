#!/usr/bin/env python3
"""The drum study through the service (issue 16): starts `repose serve` on STATE/repose.db (or
reuses the running one there), posts the adaptive sweep once, and follows it to the end. Each time
results land it writes STATE/results.csv (GET /v1/results, CSV; the `repose fit` format),
results.json and jobs.json (the same as JSON, with cost and seeds) and STATE/model.json (GET
/v1/model) so a partial study is never lost; STATE/progress.txt says where it stands. Resumable:
started again on the same STATE it finds the sweep already posted, and the daemon runs again the
jobs an earlier stop interrupted. Standard library only.

Replicates (--replicate MU_S,MU_R,RPM[,RPM...] --replicate-seeds K) are posted before the sweep
as single jobs, one per seed 1..K at each speed: the seed-to-seed scatter of a run's mean at that
point; --replicate-after posts more the same way after the sweep. --base is a JSON object of
spec fields given to every job (e.g. a stop-rule bound). --warm-start posts the sweep with
"warm_start": true: its points run as a chain, each from the flowing state of the nearest finished
one. Replicates are then warm-start jobs too: each seed is its own fill, so its first speed starts
cold and the later speeds branch from it (speeds in the order given; "force": true, so that they
are not answered by an earlier cold job of the same spec). A later speed that starts before its
seed's earlier run has finished runs cold; its result's warm_start_job_id is then null.

A study that survives stops (issue 31): --plan FILE posts a plan instead of a design (FILE holds
{"preset", "base", "points": [{mu_s, mu_r, rpm}...], "replicates": [{mu_s, mu_r, rpm, seed}...]},
e.g. docs/data/study-quick-plan.json, the points an adaptive design drew), as a sweep of listed
points and single jobs; posting it again anywhere gives the same jobs. --import CSV first imports
a results export (GET /v1/results as CSV, with its identity columns) into a fresh STATE: each run
in it is restored as a done job, so only the runs it lacks are run. --results-out PATH writes the
results CSV there too each time results land (the file to commit, slice by slice). To resume on a
new machine: drum_study.py REPOSE NEW_STATE --plan PLAN --import CSV --results-out CSV.

Usage: drum_study.py REPOSE STATE [--n 48] [--seed 16] [--workers N] [--preset quick]
                     [--base JSON] [--replicate 0.8,0.35,5 --replicate-after 0.8,0.35,20]
                     [--replicate-seeds 5] [--warm-start] [--plan FILE [--import CSV]]
                     [--results-out PATH] [--min-fit-results 12]"""
import argparse
import json
import os
import re
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

BOX = {"mu_s_lo": 0.05, "mu_s_hi": 1.0, "mu_r_lo": 0.05, "mu_r_hi": 1.0,
       "rpm_lo": 5.0, "rpm_hi": 30.0}


def get(port, path):
    with urllib.request.urlopen(f"http://127.0.0.1:{port}{path}", timeout=60) as r:
        return json.loads(r.read())


def post(port, path, body):
    req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", json.dumps(body).encode(),
                                 {"Content-Type": "application/json"}, method="POST")
    with urllib.request.urlopen(req, timeout=60) as r:
        return json.loads(r.read())


def start(args, state):
    log_file = state / "serve.log"
    skip = log_file.stat().st_size if log_file.exists() else 0  # earlier starts' lines
    log = open(log_file, "a")
    proc = subprocess.Popen([args.repose, "serve", "--db", str(state / "repose.db"), "--port", "0",
                             "--workers", str(args.workers), "--threads-per-job", str(args.threads_per_job),
                             "--min-fit-results", str(args.min_fit_results)],
                            stdout=log, stderr=subprocess.STDOUT)
    deadline = time.time() + 60
    while time.time() < deadline:
        found = re.findall(r"listening on http://127\.0\.0\.1:(\d+)",
                           log_file.read_text()[skip:])
        if found and proc.poll() is None:
            return proc, int(found[-1])
        time.sleep(0.2)
    sys.exit("drum study: the server did not start; see " + str(state / "serve.log"))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("repose")
    p.add_argument("state")
    p.add_argument("--n", type=int, default=48)
    p.add_argument("--seed", type=int, default=16)
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    p.add_argument("--threads-per-job", type=int, default=1,
                   help="OpenMP threads of each run (results do not depend on it)")
    p.add_argument("--preset", default="quick")
    p.add_argument("--base", default="{}", help="JSON object of spec fields for every job")
    p.add_argument("--replicate", default="", help="MU_S,MU_R,RPM[,RPM...]")
    p.add_argument("--replicate-after", default="", help="MU_S,MU_R,RPM[,RPM...]")
    p.add_argument("--replicate-seeds", type=int, default=5)
    p.add_argument("--warm-start", action="store_true")
    p.add_argument("--plan", help="post this plan (points and replicates) instead of a design")
    p.add_argument("--import", dest="import_csv", help="a results export to restore first")
    p.add_argument("--results-out", help="also write the results CSV here as results land")
    p.add_argument("--min-fit-results", type=int, default=12)
    args = p.parse_args()
    base = json.loads(args.base)
    state = Path(args.state)
    state.mkdir(parents=True, exist_ok=True)
    proc, port = start(args, state)
    if args.plan:
        sweep, replicates = post_plan(port, args, state)
    else:
        replicates = post_replicates(port, args.replicate, args, base, state / "replicates.json")
        sweep_file = state / "sweep.json"
        if sweep_file.exists():
            sweep = json.loads(sweep_file.read_text())
        else:
            sweep = post(port, "/v1/sweeps", {"preset": args.preset, "base": base,
                                              "design": "adaptive", "n": args.n,
                                              "seed": args.seed, "box": BOX,
                                              "warm_start": args.warm_start})
            sweep_file.write_text(json.dumps(sweep, indent=2) + "\n")
        replicates += post_replicates(port, args.replicate_after, args, base,
                                      state / "replicates-after.json")
    t0, landed = time.time(), -1
    try:
        while True:
            s = get(port, f"/v1/sweeps/{sweep['id']}")
            states = [get(port, f"/v1/jobs/{i}")["status"] for i in replicates]
            for k in ("queued", "running", "done", "failed"):
                s["counts"][k] = s["counts"].get(k, 0) + states.count(k)
            done = s["counts"].get("done", 0) + s["counts"].get("failed", 0)
            if done != landed:
                landed = done
                csv = results_csv(port, args.preset)
                (state / "results.csv").write_text(csv)
                if args.results_out:
                    Path(args.results_out).write_text(csv)
                for name, path in (("results", f"/v1/results?preset={args.preset}&limit=1000"),
                                   ("jobs", "/v1/jobs?limit=1000")):
                    (state / f"{name}.json").write_text(json.dumps(get(port, path)) + "\n")
                (state / "model.json").write_text(
                    json.dumps(get(port, f"/v1/model?preset={args.preset}"), indent=2) + "\n")
            line = (f"{time.strftime('%H:%M:%S')} sweep {s['id']}: {s['counts']} "
                    f"progress {s['progress']:.3f} eta_s {s['eta_s']} "
                    f"({time.time() - t0:.0f} s this start)")
            (state / "progress.txt").write_text(line + "\n")
            if s["counts"].get("queued", 0) == 0 and s["counts"].get("running", 0) == 0:
                # The refit runs after the last result lands, on its own thread: wait for the
                # model that rests on every result before writing the final model.json.
                model = settled_model(port, args.preset, len(csv.strip().split("\n")) - 1,
                                      args.min_fit_results)
                (state / "model.json").write_text(json.dumps(model, indent=2) + "\n")
                print("drum study: " + line)
                break
            time.sleep(10)
    finally:
        proc.terminate()
        proc.wait(60)


def settled_model(port, preset, n_results, min_fit_results, timeout=300):
    """GET /v1/model for the preset once it rests on n_results runs (the refit that follows the
    last landing has finished); after `timeout` seconds, the model as it is, with a warning. With
    fewer runs than the daemon's --min-fit-results only a bridge is refit: any other model is
    returned as it is, at once."""
    if n_results < min_fit_results:
        model = get(port, f"/v1/model?preset={preset}")
        if not str(model.get("model", "")).startswith("bridge:"):
            return model
    def rests_on_all(model):  # a fit of the preset's runs, or a bridge corrected on them
        return model.get("n") == n_results or any(
            b.get("preset") == preset and b.get("runs") == n_results
            for b in model.get("rests_on", []))

    deadline = time.time() + timeout
    while True:
        model = get(port, f"/v1/model?preset={preset}")
        if rests_on_all(model) or time.time() > deadline:
            if not rests_on_all(model):
                print(f"drum study: warning: the model rests on {model.get('n')} of {n_results} "
                      "results", flush=True)
            return model
        time.sleep(0.2)


def post_plan(port, args, state):
    """Imports --import into a fresh STATE (its runs become done jobs), then posts the plan: its
    points as one sweep and its replicates as single jobs. Posting a plan again gives back the
    same jobs (identical specs are one job), so this runs on every start. Returns (sweep, ids)."""
    plan = json.loads(Path(args.plan).read_text())
    args.preset = plan["preset"]  # what the results and model files follow
    imported = state / "imported.json"
    if args.import_csv and not imported.exists():
        req = urllib.request.Request(
            f"http://127.0.0.1:{port}/v1/results/import?preset={plan['preset']}&source=study",
            Path(args.import_csv).read_bytes(), {"Content-Type": "text/csv"}, method="POST")
        with urllib.request.urlopen(req, timeout=600) as r:
            answer = json.loads(r.read())
        imported.write_text(json.dumps(answer) + "\n")
        print(f"drum study: imported {args.import_csv}: {answer['restored_jobs']} runs restored, "
              f"{answer['already_present']} already here, {len(answer['not_restored'])} not "
              "restorable", flush=True)
    sweep = post(port, "/v1/sweeps", {"preset": plan["preset"], "base": plan.get("base", {}),
                                      "points": plan["points"]})
    (state / "sweep.json").write_text(json.dumps(sweep, indent=2) + "\n")
    # Replicates, then any points added to the plan after it was first posted (`interior`).
    ids = [post(port, "/v1/jobs", dict(plan.get("base", {}), preset=plan["preset"], **job))["id"]
           for job in plan.get("replicates", []) + plan.get("interior", [])]
    (state / "replicates.json").write_text(json.dumps(ids) + "\n")
    return sweep, ids


def post_replicates(port, point, args, base, record):
    """Posts the replicate jobs once (their ids kept in `record`) and returns their ids."""
    if record.exists():
        return json.loads(record.read_text())
    ids = []
    if point:
        mu_s, mu_r, *speeds = (float(x) for x in point.split(","))
        for rpm in speeds:
            for seed in range(1, args.replicate_seeds + 1):
                spec = dict(base, preset=args.preset, mu_s=mu_s, mu_r=mu_r, rpm=rpm, seed=seed)
                if args.warm_start:
                    spec.update(warm_start=True, force=True)
                ids.append(post(port, "/v1/jobs", spec)["id"])
    record.write_text(json.dumps(ids) + "\n")
    return ids


def results_csv(port, preset):
    req = urllib.request.Request(f"http://127.0.0.1:{port}/v1/results?preset={preset}&limit=1000",
                                 headers={"Accept": "text/csv"})
    with urllib.request.urlopen(req, timeout=60) as r:
        return r.read().decode()


if __name__ == "__main__":
    main()
