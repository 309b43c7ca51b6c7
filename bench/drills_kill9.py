"""Drill 1 of bench/drills.py: kill -9 at random moments during a 20-job tiny sweep, restart on
the same database file (docs/reliability.md, section 1)."""
import json
import random
import re
import sqlite3
import statistics
import time
from collections import Counter

from drills_common import (FINISHED, DrillError, Server, integrity_and_duplicates, log,
                           run_seconds, wait_for)

RECOVERY = re.compile(rb"(\d+) interrupted jobs queued again, (\d+) failed after")
SWEEP = {"preset": "tiny",
         "grid": {"mu_s": [0.3, 0.5, 0.7, 0.9, 1.1], "mu_r": [0.05, 0.2], "rpm": [10, 30]}}


def drill_kill9(args, tmp, report):
    """Kill rule: wait for the first result (the typical run time T), then before each kill wait
    until every job already interrupted twice has finished again and a job is running, and kill a
    seeded U(0.15, 0.85) x T later. No job can thus reach the third interruption, which recovery
    turns into `failed` (recover_interrupted(3))."""
    name, kills_wanted = "kill9", 10
    rng = random.Random(args.seed)
    db = tmp / "repose.db"
    t0 = time.monotonic()
    with Server(args.binary, db, tmp / "serve.log", "--workers", "2",
                "--threads-per-job", "1") as srv:
        srv.start()
        status, sweep = srv.call("POST", "/v1/sweeps", SWEEP)
        if status != 202:
            raise DrillError(f"POST /v1/sweeps answered {status}: {sweep}")
        job_ids = sweep["job_ids"]
        log(f"kill9: sweep {sweep['id']} queued {len(job_ids)} jobs")
        wait_for("the first result", lambda: any(j["status"] == "done" for j in srv.jobs()), 1800)
        kills, interrupted, requeued, failed_by_recovery = 0, [], 0, 0
        while kills < kills_wanted:
            jobs = wait_for("a running job and no twice-interrupted job unfinished",
                            lambda: ready_to_kill(srv.jobs()), 1800)
            if all(j["status"] in FINISHED for j in jobs):
                break
            typical = statistics.median(run_seconds(j) for j in jobs if j["status"] == "done")
            time.sleep(rng.uniform(0.15, 0.85) * typical)
            running = [j["id"] for j in srv.jobs() if j["status"] == "running"]
            srv.kill9()
            kills += 1
            interrupted.append(running)
            srv.start()
            recovered = RECOVERY.search(srv.log_since_start())
            requeued += int(recovered.group(1))
            failed_by_recovery += int(recovered.group(2))
            log(f"kill9: kill {kills}/{kills_wanted} with jobs {running} running "
                f"(T = {typical:.1f} s); recovery queued {int(recovered.group(1))} again")
        wait_for("every sweep job to finish",
                 lambda: sum(srv.call("GET", f"/v1/sweeps/{sweep['id']}")[1]["counts"].get(s, 0)
                             for s in FINISHED) == len(job_ids), 1800)
        wall = time.monotonic() - t0
        counts = srv.call("GET", f"/v1/sweeps/{sweep['id']}")[1]["counts"]
        jobs = {j["id"]: j for j in srv.jobs()}
        results = srv.call("GET", "/v1/results?preset=tiny&limit=1000")[1]["results"]
        rc, _ = srv.terminate()

    done_lines = Counter(int(m) for m in re.findall(rb"job (\d+) \(tiny\) running -> done",
                                                     (tmp / "serve.log").read_bytes()))
    per_job = Counter(r["job_id"] for r in results)
    attempts = [jobs[i]["attempts"] for i in job_ids]
    integrity, dupes = integrity_and_duplicates(db)
    con = sqlite3.connect(db)
    with_series = con.execute("SELECT COUNT(DISTINCT job_id) FROM series").fetchone()[0]
    con.close()
    report.measure(name, "wall time (start to last job done)", f"{wall:.0f} s")
    report.check(name, "kill -9 sent", kills == kills_wanted, kills)
    report.measure(name, "jobs running at each kill", " ".join(
        "[" + ",".join(map(str, r)) + "]" for r in interrupted))
    report.measure(name, "jobs requeued (attempts > 0)",
                   f"{sum(a > 0 for a in attempts)} jobs, attempts total {sum(attempts)}, "
                   f"max {max(attempts)}")
    report.check(name, "recovery: requeued = sum of attempts", requeued == sum(attempts),
                 f"{requeued} requeued, {failed_by_recovery} failed after 3 interruptions")
    counts = {k: v for k, v in counts.items() if v}
    report.check(name, "GET /v1/sweeps/{id} counts", counts == {"done": len(job_ids)},
                 json.dumps(counts))
    report.check(name, "GET /v1/jobs: all sweep jobs done",
                 all(jobs[i]["status"] == "done" for i in job_ids),
                 dict(Counter(jobs[i]["status"] for i in job_ids)))
    # At most one: a kill between the commit and its log line would leave none.
    report.check(name, "log: no job logged 'running -> done' twice",
                 max(done_lines.values(), default=0) <= 1,
                 f"{sum(done_lines.values())} lines for {len(done_lines)} jobs")
    report.check(name, "GET /v1/results: one result per job",
                 len(results) == len(job_ids) and all(per_job[i] == 1 for i in job_ids),
                 f"{len(results)} results for {len(per_job)} job ids")
    report.check(name, "sqlite: job ids with > 1 result", not dupes, dupes or "none")
    report.check(name, "sqlite: jobs with a series", with_series == len(job_ids), with_series)
    report.check(name, "PRAGMA integrity_check", integrity == "ok", integrity)
    report.check(name, "SIGTERM at the end: exit status", rc == 0, rc)


def ready_to_kill(jobs):
    """The job list once a kill may be timed (or the sweep is over), else None."""
    if all(j["status"] in FINISHED for j in jobs):
        return jobs
    twice = any(j["attempts"] >= 2 and j["status"] not in FINISHED for j in jobs)
    running = any(j["status"] == "running" for j in jobs)
    return jobs if running and not twice else None
