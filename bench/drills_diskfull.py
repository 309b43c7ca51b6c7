"""Drill 2 of bench/drills.py: the database on a full 4 MiB tmpfs (needs root): clear errors, no
job stuck, recovery once space returns (docs/reliability.md, section 2)."""
import errno
import json
import os
import re
import subprocess
import time

from drills_common import (FINISHED, DrillError, Server, integrity_and_duplicates, log,
                           run_seconds, wait_for)

# Text that would betray SQL or SQLite internals in an error body.
SQL_TEXT = re.compile(r"insert\s+into|select\s.*\sfrom|update\s+\w+\s+set|sqlite|or disk is full",
                      re.IGNORECASE)
IMPORT_CSV = b"rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n10,0.5,0.2,30.5,0.4\n20,0.8,0.35,36.0,0.3\n"


def fill(path):
    """Writes zeros to path until the file system refuses (ENOSPC); returns the bytes written."""
    written = 0
    chunk = bytes(64 * 1024)
    with open(path, "wb", buffering=0) as f:
        try:
            while True:
                written += f.write(chunk)
        except OSError as e:
            if e.errno != errno.ENOSPC:
                raise
    return written


def check_refused(report, name, item, status, body):
    """A write refused on a full disk: 507 storage_full, JSON error, no SQL text."""
    text = body.decode("utf-8", "replace")
    try:
        code = json.loads(text)["error"]["code"]
    except (ValueError, KeyError, TypeError):
        code = None
    report.check(name, item, status == 507 and code == "storage_full" and not SQL_TEXT.search(text),
                 f"{status} {text[:110]}")


def drill_diskfull(args, tmp, report):
    name = "diskfull"
    if os.geteuid() != 0:
        report.measure(name, "skipped", "needs root to mount a tmpfs")
        log("diskfull: skipped (not root)")
        return
    mnt = tmp / "tmpfs"
    mnt.mkdir()
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=4m", "tmpfs", str(mnt)], check=True)
    try:
        with Server(args.binary, mnt / "repose.db", tmp / "serve.log", "--workers", "1",
                    "--threads-per-job", "2") as srv:
            diskfull_with_server(srv, mnt, report)
    finally:
        subprocess.run(["umount", str(mnt)], check=False)


def diskfull_with_server(srv, mnt, report):
    name = "diskfull"
    srv.start()
    # A: space returns while the worker retries the result write (every 2 s): the job is done.
    jid, space_back = full_disk_run(srv, mnt, report, mu_s=0.5, full_until_attempt=2,
                                    probe_api=True)
    try:
        final = wait_for(f"job {jid} to finish once space returned",
                         lambda: (j := srv.job(jid))["status"] in FINISHED and j, 60)
        report.check(name, "A space back: job finished", final["status"] == "done",
                     f"{final['status']} {time.monotonic() - space_back:.1f} s after")
    except DrillError as e:
        report.check(name, "A space back: job finished", False, f"{e}; {srv.job(jid)['status']}")
    # B: the disk stays full past the 15 attempts: the job must end failed, not stay running.
    jid, space_back = full_disk_run(srv, mnt, report, mu_s=0.9, full_until_attempt=16,
                                    probe_api=False)
    try:
        final = wait_for(f"job {jid} to finish once space returned",
                         lambda: (j := srv.job(jid))["status"] in FINISHED and j, 60)
        report.check(name, "B space back: job failed with the reason",
                     final["status"] == "failed" and "could not be stored" in final["error"],
                     f"{final['status']} {time.monotonic() - space_back:.1f} s after: "
                     f"{final['error']}")
    except DrillError as e:
        report.check(name, "B space back: job failed with the reason", False,
                     f"{e}; {srv.job(jid)['status']}")

    status, later = srv.call("POST", "/v1/jobs", {"preset": "tiny", "mu_s": 0.7, "mu_r": 0.1,
                                                  "rpm": 20})
    report.check(name, "space back: POST /v1/jobs", status == 202, status)
    if status == 202:
        final = wait_for(f"job {later['id']} to finish",
                         lambda: (j := srv.job(later["id"]))["status"] in FINISHED and j, 900)
        report.check(name, "space back: later job", final["status"] == "done",
                     f"{final['status']} in {run_seconds(final):.0f} s")
    status, body = srv.request("POST", "/v1/results/import?preset=quick&source=drill", IMPORT_CSV)
    report.check(name, "space back: import", status == 200, f"{status} {body[:60].decode()}")
    running = [j["id"] for j in srv.jobs() if j["status"] == "running"]
    report.check(name, "jobs left running", not running, running or "none")
    rc, seconds = srv.terminate()
    report.check(name, "SIGTERM: exit status", rc == 0, f"{rc} after {seconds:.1f} s")
    integrity, _ = integrity_and_duplicates(mnt / "repose.db")
    report.check(name, "PRAGMA integrity_check", integrity == "ok", integrity)


def full_disk_run(srv, mnt, report, mu_s, full_until_attempt, probe_api):
    """Queues a tiny job, fills the disk once it rotates, waits until the worker has failed to
    record the outcome full_until_attempt times, then deletes the filler; returns the job id
    and the moment the space came back."""
    name, phase = "diskfull", "A" if probe_api else "B"
    status, job = srv.call("POST", "/v1/jobs", {"preset": "tiny", "mu_s": mu_s, "mu_r": 0.1,
                                                "rpm": 20})
    if status != 202:
        raise DrillError(f"POST /v1/jobs answered {status}: {job}")
    jid = job["id"]
    wait_for(f"job {jid} to rotate", lambda: srv.job(jid).get("phase") == "rotate", 900)
    filler = mnt / "filler"
    written = fill(filler)
    free = os.statvfs(mnt).f_bavail * os.statvfs(mnt).f_frsize
    log(f"diskfull: job {jid} rotating; filler {written} B written, {free} B free")
    report.measure(name, f"{phase} job {jid}: filler written / free", f"{written} B / {free} B")
    if probe_api:
        status, _ = srv.request("GET", "/v1/health")
        report.check(name, "disk full: GET /v1/health", status == 200, status)
        status, body = srv.request("POST", "/v1/jobs",
                                   {"preset": "tiny", "mu_s": 1.1, "mu_r": 0.1, "rpm": 20})
        check_refused(report, name, "disk full: POST /v1/jobs", status, body)
        status, body = srv.request("POST", "/v1/results/import?preset=quick&source=drill",
                                   IMPORT_CSV)
        check_refused(report, name, "disk full: POST /v1/results/import", status, body)
    marker = f"job {jid} (tiny): recording the outcome failed (attempt {full_until_attempt})"
    wait_for(f"'{marker}' in the log", lambda: marker.encode() in srv.log_since_start(), 900)
    during = srv.job(jid)["status"]
    status, _ = srv.request("GET", "/v1/health")
    report.check(name, f"{phase} run ended, {full_until_attempt} failed writes: job / health",
                 during == "running" and status == 200, f"{during} / {status}")
    filler.unlink()
    return jid, time.monotonic()
