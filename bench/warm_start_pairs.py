#!/usr/bin/env python3
"""Warm start against cold start (issue 16): for finished jobs of a running `repose serve` (cold
starts from the settled bed), runs the same inputs again with `repose run --warm-start`, each from
the flowing state the previous run of the chain ended in (the first from FLOW), and prints the
steady means side by side with their errors, and the rotation each needed (simulated seconds, which
cost the same in both: wall times depend on what else the machine was running).

Usage: warm_start_pairs.py REPOSE URL FLOW OUT_DIR JOB_ID [JOB_ID ...]
Standard library only; one run at a time, one thread each."""
import json
import math
import subprocess
import sys
import urllib.request
from pathlib import Path


def job(url, job_id):
    with urllib.request.urlopen(f"{url}/v1/jobs/{job_id}", timeout=60) as r:
        return json.loads(r.read())


def main():
    repose, url, flow, out = sys.argv[1], sys.argv[2].rstrip("/"), sys.argv[3], Path(sys.argv[4])
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for job_id in sys.argv[5:]:
        cold = job(url, job_id)
        assert cold["status"] == "done", f"job {job_id} is {cold['status']}"
        spec_file = out / f"job-{job_id}.spec.json"
        spec_file.write_text(json.dumps(cold["spec"]))
        result_file, next_flow = out / f"warm-{job_id}.json", out / f"warm-{job_id}.flow"
        if not result_file.exists():
            run = subprocess.run([repose, "run", str(spec_file), "--threads", "1", "--warm-start",
                                  flow, "--flow-out", str(next_flow), "--json"],
                                 check=True, capture_output=True, text=True)
            result_file.write_text(run.stdout)
        warm = json.loads(result_file.read_text())
        rows.append((cold, warm))
        flow = str(next_flow)
    print("| job | mu_s | mu_r | rpm | from (mu_s, mu_r, rpm) | cold AoR [deg] | warm AoR [deg] | "
          "warm - cold [deg] | in combined sd | steady from, cold / warm [s] | "
          "rotation simulated, cold / warm [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for cold, warm in rows:
        c, i, w = cold["result"], cold["inputs"], warm
        sd = math.hypot(c["aor_sd_deg"], w["aor_sd_deg"])
        src = w["warm_start"]
        print(f"| {cold['id']} | {i['mu_s']:.3f} | {i['mu_r']:.3f} | {i['rpm']:.1f} | "
              f"({src['mu_s']:.3f}, {src['mu_r']:.3f}, {src['rpm']:.1f}) | "
              f"{c['aor_mean_deg']:.2f} +- {c['aor_sd_deg']:.2f} | "
              f"{w['aor_mean_deg']:.2f} +- {w['aor_sd_deg']:.2f} | "
              f"{w['aor_mean_deg'] - c['aor_mean_deg']:+.2f} | "
              f"{(w['aor_mean_deg'] - c['aor_mean_deg']) / sd:+.1f} | "
              f"{c['steady_from_s']:.1f} / {w['steady_from_s']:.1f} | "
              f"{c['steady_to_s']:.1f} / {w['steady_to_s']:.1f} |")
    cold_t = sum(c["result"]["steady_to_s"] for c, _ in rows)
    warm_t = sum(w["steady_to_s"] for _, w in rows)
    print(f"\nrotation simulated: cold {cold_t:.1f} s, warm {warm_t:.1f} s "
          f"({1 - warm_t / cold_t:.0%} saved)")


if __name__ == "__main__":
    main()
