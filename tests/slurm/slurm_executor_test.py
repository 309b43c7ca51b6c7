#!/usr/bin/env python3
"""The Slurm executor against a real Slurm (issue 15): a single-node cluster on loopback
(cluster.py), a real `repose serve --executor slurm`, and these drills:

  1. a sweep of 8 tiny jobs runs to done through Slurm, with results, series and a refit, and
     each AoR equals the same spec run by `repose serve --executor local` (bit for bit);
     1b. a job Slurm holds PENDING (submitted with --hold) reads phase "pending" until released,
     then runs to done;
  2. a job scancel'ed behind the daemon's back is noticed and submitted again (attempts 1, a
     second sbatch, running again under a new Slurm id);
  3. that job, then cancelled through the API (a `coarse` one, which cannot finish first),
     leaves squeue within 5 s and ends cancelled;
  4. a warm-start job posted after another of its branch has landed rotates on from that one's
     flow (--warm-start in its job script, warm_start_job_id in its result);
  5. the daemon is killed with SIGKILL while jobs run in Slurm and started again: no job is
     submitted twice (sbatch calls counted by a wrapper on PATH), each ends done exactly once;
  6. the cluster is torn down (its own processes, by pid).

Prints the measured overheads (Slurm against local, same sweep) and writes them as JSON to
OUT_DIR/slurm_drills.json. Needs root (it starts slurmctld/slurmd); installs slurm-wlm and munge
when missing. Standard library only.

Usage: slurm_executor_test.py PATH/TO/repose OUT_DIR"""
import json
import os
import sqlite3
import subprocess
import sys
import tempfile
import time
from datetime import datetime
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cluster import SlurmCluster  # noqa: E402
from daemon import Daemon  # noqa: E402

# 8 tiny jobs: enough for eq. 3's six coefficients to leave degrees of freedom in the refit.
SWEEP = {"preset": "tiny", "grid": {"mu_s": [0.3, 0.7], "mu_r": [0.05, 0.4], "rpm": [10, 30]}}
FINAL = ("done", "failed", "cancelled")


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def when(stamp):
    return datetime.fromisoformat(stamp.replace("Z", "+00:00")).timestamp()


def wait_for(what, predicate, timeout, step=0.25):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(step)
    raise AssertionError(f"timed out after {timeout} s waiting for {what}")


def wait_final(daemon, ids, timeout):
    def all_final():
        jobs = [daemon.get(f"/v1/jobs/{i}") for i in ids]
        return jobs if all(j["status"] in FINAL for j in jobs) else None
    return wait_for(f"jobs {ids} to finish", all_final, timeout)


def squeue_ids(env):
    r = subprocess.run(["squeue", "-h", "--me", "-o", "%i|%T"], env=env, capture_output=True,
                       text=True, check=True)
    return dict(line.split("|") for line in r.stdout.split())


def slurm_id(job):
    ref = job.get("executor_ref") or ""
    return ref.split(":", 1)[1] if ref.startswith("slurm:") else None


def wait_running_in_slurm(daemon, env, job_id, timeout=120):
    def running():
        job = daemon.get(f"/v1/jobs/{job_id}")
        sid = slurm_id(job)
        return sid if sid and squeue_ids(env).get(sid) == "RUNNING" else None
    return wait_for(f"job {job_id} to run in Slurm", running, timeout)


def post_job(daemon, spec):
    status, body = daemon.request("POST", "/v1/jobs", spec)
    check(status in (200, 202), f"POST /v1/jobs {spec}: {status} {body}")
    return body["id"]


def sweep_aor(daemon, jobs):
    out = {}
    for j in jobs:
        check(j["status"] == "done", f"job {j['id']} ended {j['status']}: {j['error']}")
        key = (j["inputs"]["mu_s"], j["inputs"]["mu_r"], j["inputs"]["rpm"])
        out[key] = j["result"]["aor_mean_deg"]
    return out


def run_sweep(daemon, timeout):
    t0 = time.monotonic()
    status, sweep = daemon.request("POST", "/v1/sweeps", SWEEP)
    check(status in (200, 202), f"POST /v1/sweeps: {status} {sweep}")
    jobs = wait_final(daemon, sweep["job_ids"], timeout)
    return jobs, time.monotonic() - t0


def overheads(jobs):
    """Per job: the daemon's running span (claim to ingest) minus the run's own wall time."""
    spans = [when(j["finished_at"]) - when(j["started_at"]) for j in jobs]
    runs = [j["result"]["wall_time_s"] for j in jobs]
    return {"mean_span_s": sum(spans) / len(spans), "mean_run_wall_s": sum(runs) / len(runs),
            "mean_overhead_s": sum(s - r for s, r in zip(spans, runs)) / len(spans)}


def slurm_times(env, jobs):
    """Submission to start and end to ingest, per job, from Slurm's own times (whole seconds,
    local time) against the daemon's started_at (the sbatch call) and finished_at (the ingest)."""
    start, ingest = [], []
    for j in jobs:
        r = subprocess.run(["scontrol", "show", "job", "-o", slurm_id(j)], env=env,
                           capture_output=True, text=True, check=True)
        fields = dict(f.split("=", 1) for f in r.stdout.split() if "=" in f)
        start.append(datetime.fromisoformat(fields["StartTime"]).timestamp() - when(j["started_at"]))
        ingest.append(when(j["finished_at"]) - datetime.fromisoformat(fields["EndTime"]).timestamp())
    return {"submit_to_start_s": start, "end_to_ingest_s": ingest}


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    binary, out_dir = os.path.abspath(sys.argv[1]), Path(sys.argv[2])
    out_dir.mkdir(parents=True, exist_ok=True)
    if os.geteuid() != 0:
        print("slurm test: skipped, needs root (it starts slurmctld and slurmd)")
        sys.exit(77)
    figures = {}
    t_start = time.monotonic()
    tmp = Path(tempfile.mkdtemp(prefix="repose-slurm-"))
    tmp.chmod(0o755)
    cpus = os.cpu_count() or 1

    # The same sweep through the local executor first: the reference AoR and timings.
    local = Daemon(binary, str(tmp / "local"), ["--executor", "local", "--workers", str(cpus),
                                                "--threads-per-job", "1"])
    os.makedirs(local.folder)
    local.start()
    try:
        local_jobs, local_wall = run_sweep(local, 900)
        local_aor = sweep_aor(local, local_jobs)
        figures["local"] = {"sweep_wall_s": local_wall, **overheads(local_jobs)}
    finally:
        local.stop()

    t_cluster = time.monotonic()
    with SlurmCluster(tmp / "cluster") as cluster:
        figures["cluster_start_s"] = time.monotonic() - t_cluster
        env = dict(cluster.env)
        wrappers = tmp / "bin"
        wrappers.mkdir()
        sbatch_log = tmp / "sbatch.log"
        hold_next = tmp / "hold-next"  # while it exists, the next sbatch submits held (drill 1b)
        real_sbatch = subprocess.run(["sh", "-c", "command -v sbatch"], capture_output=True,
                                     text=True, check=True).stdout.strip()
        (wrappers / "sbatch").write_text(
            f'#!/bin/sh\necho "$@" >> {sbatch_log}\n'
            f'if rm {hold_next} 2>/dev/null; then exec {real_sbatch} --hold "$@"; fi\n'
            f'exec {real_sbatch} "$@"\n')
        (wrappers / "sbatch").chmod(0o755)
        env["PATH"] = f"{wrappers}:{env['PATH']}"

        def submissions(job_id):
            if not sbatch_log.exists():
                return 0
            name = f"--job-name=repose-job-{job_id} "
            return sum(name in line + " " for line in sbatch_log.read_text().splitlines())

        slurm = Daemon(binary, str(tmp / "slurm"),
                       ["--executor", "slurm", "--threads-per-job", "1", "--slurm-poll-s", "0.5",
                        "--min-fit-results", "8"], env)
        os.makedirs(slurm.folder)
        slurm.start()
        try:
            # 1. The sweep through Slurm.
            executor = slurm.get("/v1/executor")
            check(executor["kind"] == "slurm", f"GET /v1/executor: {executor}")
            check(slurm.get("/v1/health")["executor"] == "slurm", "health does not say slurm")
            jobs, wall = run_sweep(slurm, 900)
            aor = sweep_aor(slurm, jobs)
            for key, value in local_aor.items():
                check(aor.get(key) == value,
                      f"AoR at {key}: slurm {aor.get(key)!r} != local {value!r} (deterministic)")
            for j in jobs:
                series = slurm.get(f"/v1/jobs/{j['id']}/series")
                check(len(series["t_s"]) > 10, f"job {j['id']}: series of {len(series['t_s'])}")
                check(submissions(j["id"]) == 1, f"job {j['id']}: {submissions(j['id'])} sbatch")
            model = wait_for("the tiny refit",
                             lambda: (m := slurm.get("/v1/model?preset=tiny"))["version"] > 0
                             and m, 60)
            figures["slurm"] = {"sweep_wall_s": wall, **overheads(jobs), **slurm_times(env, jobs)}
            figures["refit_version"] = model["version"]
            print(f"slurm test: sweep of {len(jobs)} tiny jobs done through Slurm in {wall:.1f} s "
                  f"(local {local_wall:.1f} s), AoR identical; refit to version "
                  f"{model['version']}")

            # 1b. A job Slurm holds PENDING reads phase "pending", not "fill" as if it ran, and
            # leaves it when Slurm starts it.
            hold_next.touch()
            held = post_job(slurm, {"preset": "tiny", "mu_s": 0.5, "mu_r": 0.2, "rpm": 20})
            hsid = wait_for("the held job's Slurm id",
                            lambda: slurm_id(slurm.get(f"/v1/jobs/{held}")), 60)
            check(squeue_ids(env).get(hsid) == "PENDING", f"held job: {squeue_ids(env)}")
            job = wait_for("the held job to read phase pending",
                           lambda: (j := slurm.get(f"/v1/jobs/{held}"))["phase"] == "pending"
                           and j, 30)
            check(job["status"] == "running", f"held job: {job}")
            time.sleep(1.5)  # three polls later, still held
            job = slurm.get(f"/v1/jobs/{held}")
            check(job["phase"] == "pending", f"held job after 1.5 s: {job}")
            check(slurm.get("/v1/executor")["pending"] == 1, "GET /v1/executor: not 1 pending")
            subprocess.run(["scontrol", "release", hsid], env=env, check=True)
            wait_for("the released job to leave phase pending",
                     lambda: (j := slurm.get(f"/v1/jobs/{held}"))["phase"] != "pending", 120)
            job = wait_final(slurm, [held], 300)[0]
            check(job["status"] == "done", f"released job ended {job['status']}: {job['error']}")
            print("slurm test: a held job read phase pending, then ran to done once released")

            # 2. scancel behind the daemon's back: noticed, submitted again and running again;
            # 3. then cancelled through the API. A `coarse` job (20 s of wall time or more), not
            # a tiny one (seconds): a tiny victim could finish before a cancel reached it (seen on
            # a loaded machine, where it then ended done with its result, which is right), and
            # a finished run is kept as done. That its second run completes is the other drills'
            # part (the sweep, the restart): here it is cancelled once it runs.
            victim = post_job(slurm, {"preset": "coarse", "mu_s": 0.45, "mu_r": 0.1, "rpm": 20})
            sid = wait_running_in_slurm(slurm, env, victim)
            # Slurm shows RUNNING from the allocation on; a cancel while slurmd is still
            # launching the batch step misses the run, which then ends done (seen in CI: a
            # scancel 31 ms after the launch). Cancel once the run itself has reported: the
            # daemon sets phase "fill" when it submits, and only the run's own progress.json
            # says "settle" or "rotate".
            wait_for("the victim's run to report progress",
                     lambda: slurm.get(f"/v1/jobs/{victim}")["phase"] in ("settle", "rotate"),
                     120)
            subprocess.run(["scancel", sid], env=env, check=True)
            t0 = time.monotonic()
            # Noticed at the next squeue poll (0.3-0.5 s on an idle machine); the bound is wide
            # for loaded machines, and the figure printed below is the measured one.
            try:
                wait_for("the daemon to notice the scancel",
                         lambda: slurm.get(f"/v1/jobs/{victim}")["attempts"] == 1, 90)
            except AssertionError as e:
                raise AssertionError(f"{e}; the job: {slurm.get(f'/v1/jobs/{victim}')}; "
                                     f"squeue: {squeue_ids(env)}\n{cluster.log_tail()}") from None
            figures["scancel_noticed_s"] = time.monotonic() - t0
            again = wait_running_in_slurm(slurm, env, victim)
            check(again != sid, f"the second run has the scancelled run's Slurm id {sid}")
            check(submissions(victim) == 2, f"scancelled job: {submissions(victim)} sbatch calls")
            check(slurm.get(f"/v1/jobs/{victim}")["status"] == "running",
                  f"scancelled job not running again: {slurm.get(f'/v1/jobs/{victim}')}")
            print(f"slurm test: scancel {sid} behind the daemon's back noticed in "
                  f"{figures['scancel_noticed_s']:.1f} s, job {victim} submitted again as {again}")
            t0 = time.monotonic()
            status, _ = slurm.request("DELETE", f"/v1/jobs/{victim}")
            check(status in (200, 202), f"DELETE /v1/jobs/{victim}: {status}")
            wait_for("the job to leave squeue", lambda: again not in squeue_ids(env), 5, 0.1)
            figures["api_cancel_gone_from_squeue_s"] = time.monotonic() - t0
            job = wait_final(slurm, [victim], 30)[0]
            check(job["status"] == "cancelled", f"cancelled job ended {job['status']}")
            print(f"slurm test: DELETE /v1/jobs/{victim}: gone from squeue in "
                  f"{figures['api_cancel_gone_from_squeue_s']:.1f} s, status cancelled")

            # 4. Warm start: the second job of a branch branches from the first's flow.
            warm = {"preset": "tiny", "mu_r": 0.2, "rpm": 20, "warm_start": True}
            first = wait_final(slurm, [post_job(slurm, {**warm, "mu_s": 0.55})], 300)[0]
            second = wait_final(slurm, [post_job(slurm, {**warm, "mu_s": 0.6})], 300)[0]
            for j in (first, second):
                check(j["status"] == "done", f"warm job {j['id']} ended {j['status']}: {j['error']}")
            check(first["result"]["warm_start_job_id"] is None,
                  f"first warm job branched from {first['result']['warm_start_job_id']}")
            check(second["result"]["warm_start_job_id"] == first["id"],
                  f"second warm job branched from {second['result']['warm_start_job_id']}, "
                  f"not job {first['id']}")
            print(f"slurm test: warm-start job {second['id']} rotated on from job {first['id']}'s "
                  f"flow")

            # 5. SIGKILL the daemon while jobs run in Slurm, start it again.
            batch = [post_job(slurm, {"preset": "tiny", "mu_s": 0.7, "mu_r": r, "rpm": 20})
                     for r in (0.05, 0.15, 0.25, 0.35)]
            wait_for("all four placed in Slurm",
                     lambda: all(slurm_id(slurm.get(f"/v1/jobs/{i}")) for i in batch), 60)
            placed = {i: slurm_id(slurm.get(f"/v1/jobs/{i}")) for i in batch}
            wait_running_in_slurm(slurm, env, batch[0])
            slurm.kill9()
            # Let at least one finish while the daemon is down.
            wait_for("a job to finish while the daemon is down",
                     lambda: any(s not in squeue_ids(env) for s in placed.values()), 300, 0.5)
            slurm.start()
            jobs = wait_final(slurm, batch, 600)
            db = sqlite3.connect(f"file:{slurm.db}?mode=ro", uri=True)
            for j in jobs:
                check(j["status"] == "done", f"job {j['id']} after restart: {j['status']}")
                check(submissions(j["id"]) == 1,
                      f"job {j['id']} was submitted {submissions(j['id'])} times")
                n = db.execute("SELECT COUNT(*) FROM results WHERE job_id = ?", (j["id"],)).fetchone()[0]
                check(n == 1, f"job {j['id']} has {n} results")
            db.close()
            check("re-attached" in slurm.log(), "the restart log does not say re-attached")
            print(f"slurm test: kill -9 with {len(batch)} jobs in Slurm, restart: each submitted "
                  f"once, each done once")
            status = slurm.stop()
            check(status == 0, f"repose serve exited {status} on SIGTERM")
        finally:
            slurm.stop()
            (out_dir / "serve.log").write_text(slurm.log())
    pids = cluster.pids
    check(not pids, f"cluster processes left: {pids}")
    figures["total_s"] = time.monotonic() - t_start
    (out_dir / "slurm_drills.json").write_text(json.dumps(figures, indent=2) + "\n")
    print("slurm test: figures " + json.dumps(figures))
    print(f"slurm test: passed in {figures['total_s']:.0f} s")


if __name__ == "__main__":
    main()
