#!/usr/bin/env python3
"""Warm start against cold start (issue 16). For finished jobs of a running `repose serve` (cold
starts from the settled bed), runs the same inputs again warm and prints the steady means side by
side with their errors, and the rotation each needed (simulated seconds, which cost the same in
both: wall times depend on what else the machine was running).

  warm_start_pairs.py service URL JOB_ID [JOB_ID ...]
      posts each job's spec again to the same server with "warm_start": true (and "force", and its preset), one
      at a time in the order given, so each rotates on from the nearest flow the server has by
      then (the first of a fresh branch starts cold and leaves the first flow);
  warm_start_pairs.py cli REPOSE URL FLOW OUT_DIR JOB_ID [JOB_ID ...]
      runs each with `repose run --warm-start`, from the flow the previous run of the chain
      ended in (the first from FLOW), one thread each.

Standard library only; one run at a time."""
import json
import math
import subprocess
import sys
import time
import urllib.request
from pathlib import Path


def request(url, method="GET", body=None):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(url, data=data, method=method,
                                 headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=60) as r:
        return json.loads(r.read())


def job(url, job_id):
    return request(f"{url}/v1/jobs/{job_id}")


def finished_cold(url, job_id):
    cold = job(url, job_id)
    assert cold["status"] == "done", f"job {job_id} is {cold['status']}"
    return cold


def warm_by_service(url, job_ids):
    """(cold job, warm result with its source inputs) per job, through the service."""
    rows = []
    for job_id in job_ids:
        cold = finished_cold(url, job_id)
        posted = request(f"{url}/v1/jobs", "POST",
                         {**cold["spec"], "preset": cold["preset"], "warm_start": True,
                          "force": True})
        while (warm := job(url, posted["id"]))["status"] not in ("done", "failed", "cancelled"):
            time.sleep(2)
        assert warm["status"] == "done", f"warm job {warm['id']}: {warm['error']}"
        result = dict(warm["result"])
        source = result["warm_start_job_id"]
        result["from"] = job(url, source)["inputs"] if source is not None else None
        rows.append((cold, result))
    return rows


def warm_by_cli(repose, url, flow, out, job_ids):
    """(cold job, warm result with its source inputs) per job, with `repose run`."""
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for job_id in job_ids:
        cold = finished_cold(url, job_id)
        spec_file = out / f"job-{job_id}.spec.json"
        spec_file.write_text(json.dumps(cold["spec"]))
        result_file, next_flow = out / f"warm-{job_id}.json", out / f"warm-{job_id}.flow"
        if not result_file.exists():
            run = subprocess.run([repose, "run", str(spec_file), "--threads", "1", "--warm-start",
                                  flow, "--flow-out", str(next_flow), "--json"],
                                 check=True, capture_output=True, text=True)
            result_file.write_text(run.stdout)
        result = json.loads(result_file.read_text())
        result["from"] = result["warm_start"]
        rows.append((cold, result))
        flow = str(next_flow)
    return rows


def print_table(rows):
    print("| job | mu_s | mu_r | rpm | from (mu_s, mu_r, rpm) | cold AoR [deg] | warm AoR [deg] | "
          "warm - cold [deg] | in combined sd | steady from, cold / warm [s] | "
          "rotation simulated, cold / warm [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for cold, w in rows:
        c, i, src = cold["result"], cold["inputs"], w["from"]
        sd = math.hypot(c["aor_sd_deg"], w["aor_sd_deg"])
        origin = f"({src['mu_s']:.3f}, {src['mu_r']:.3f}, {src['rpm']:.1f})" if src else "cold"
        print(f"| {cold['id']} | {i['mu_s']:.3f} | {i['mu_r']:.3f} | {i['rpm']:.1f} | {origin} | "
              f"{c['aor_mean_deg']:.2f} +- {c['aor_sd_deg']:.2f} | "
              f"{w['aor_mean_deg']:.2f} +- {w['aor_sd_deg']:.2f} | "
              f"{w['aor_mean_deg'] - c['aor_mean_deg']:+.2f} | "
              f"{(w['aor_mean_deg'] - c['aor_mean_deg']) / sd:+.1f} | "
              f"{c['steady_from_s']:.1f} / {w['steady_from_s']:.1f} | "
              f"{c['steady_to_s']:.1f} / {w['steady_to_s']:.1f} |")
    warm_rows = [(c, w) for c, w in rows if w["from"]]
    cold_t = sum(c["result"]["steady_to_s"] for c, _ in warm_rows)
    warm_t = sum(w["steady_to_s"] for _, w in warm_rows)
    if cold_t > 0:
        print(f"\nrotation simulated by the warm-started runs: cold {cold_t:.1f} s, warm "
              f"{warm_t:.1f} s ({1 - warm_t / cold_t:.0%} saved)")


def main():
    args = sys.argv[1:]
    if len(args) >= 3 and args[0] == "service":
        rows = warm_by_service(args[1].rstrip("/"), args[2:])
    elif len(args) >= 6 and args[0] == "cli":
        rows = warm_by_cli(args[1], args[2].rstrip("/"), args[3], Path(args[4]), args[5:])
    else:
        sys.exit(__doc__)
    print_table(rows)


if __name__ == "__main__":
    main()
