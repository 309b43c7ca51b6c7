#!/usr/bin/env python3
"""Seed scatter of a run's steady mean AoR against the error each run estimates for itself.

Reads run directories written by `repose run --out DIR` (result.json, series.csv), groups them by
rpm and prints, per run, the steady mean, the series std, the standard error of the mean from
the window's integrated autocorrelation time (Sokal's window, c = 5; the estimator of
engine/drum/statistics.cpp, written again here independently), particle-steps and wall time;
per rpm, the mean over seeds, the seed-to-seed standard deviation of the means, and the mean
estimated standard error. Standard library only.

Usage: seed_scatter.py RUN_DIR... [--json]"""
import json
import math
import sys
from collections import defaultdict
from pathlib import Path


def sem(y):
    n = len(y)
    if n < 3:
        return 0.0, 1.0
    m = sum(y) / n
    d = [v - m for v in y]
    c0 = sum(v * v for v in d) / n
    if c0 <= 0:
        return 0.0, 1.0
    tau = 1.0
    for lag in range(1, n // 2):
        tau += 2.0 * sum(d[i] * d[i + lag] for i in range(n - lag)) / n / c0
        if lag >= 5.0 * tau:
            break
    tau = max(1.0, tau)
    return math.sqrt(c0 * n / (n - 1) * tau / n), tau


def read_run(folder):
    folder = Path(folder)
    result = json.loads((folder / "result.json").read_text())
    t, aor = [], []
    for line in (folder / "series.csv").read_text().splitlines()[1:]:
        a, b = line.split(",")
        t.append(float(a))
        aor.append(float(b))
    lo, hi = result["steady_from_s"], result["steady_to_s"]
    window = [y for x, y in zip(t, aor) if lo - 1e-9 <= x <= hi + 1e-9]
    err, tau = sem(window)
    spec = result.get("spec", {})
    return {"dir": str(folder), "rpm": spec.get("rpm"), "seed": spec.get("seed"),
            "aor_mean_deg": result["aor_mean_deg"], "aor_std_deg": result["aor_std_deg"],
            "sem_deg": err, "tau_s": tau * 0.1, "window_s": hi - lo, "steady": result["steady"],
            "particle_steps": result["n_particles"] * (result["steps"] + result["settle_steps"]),
            "rotation_steps": result["steps"], "n_particles": result["n_particles"],
            "wall_s": result["wall_time_s"], "settle_wall_s": result["settle_wall_time_s"]}


def main():
    args = [a for a in sys.argv[1:] if a != "--json"]
    if not args:
        sys.exit(__doc__)
    runs = [read_run(a) for a in args]
    groups = defaultdict(list)
    for r in runs:
        groups[r["rpm"]].append(r)
    summary = []
    for rpm in sorted(groups):
        rs = groups[rpm]
        means = [r["aor_mean_deg"] for r in rs]
        m = sum(means) / len(means)
        sd = math.sqrt(sum((x - m) ** 2 for x in means) / (len(means) - 1)) if len(means) > 1 else 0
        summary.append({"rpm": rpm, "runs": len(rs), "mean_deg": m, "seed_sd_deg": sd,
                        "mean_sem_deg": sum(r["sem_deg"] for r in rs) / len(rs),
                        "mean_std_deg": sum(r["aor_std_deg"] for r in rs) / len(rs)})
    if "--json" in sys.argv:
        print(json.dumps({"runs": runs, "by_rpm": summary}, indent=2))
        return
    print("rpm seed  mean_deg  std_deg  sem_deg  tau_s  window_s  particle-steps  wall_s")
    for r in runs:
        print(f"{r['rpm']:>3} {r['seed']:>4}  {r['aor_mean_deg']:8.3f}  {r['aor_std_deg']:7.3f}  "
              f"{r['sem_deg']:7.3f}  {r['tau_s']:5.2f}  {r['window_s']:8.1f}  "
              f"{r['particle_steps']:14.4g}  {r['wall_s'] + r['settle_wall_s']:6.0f}")
    for s in summary:
        print(f"rpm {s['rpm']}: {s['runs']} seeds, mean {s['mean_deg']:.3f} deg, seed-to-seed sd "
              f"{s['seed_sd_deg']:.3f}, mean estimated sem {s['mean_sem_deg']:.3f}, "
              f"mean series std {s['mean_std_deg']:.3f}")


if __name__ == "__main__":
    main()
