#!/usr/bin/env python3
"""Eq. 3 and the closed loop's extended form checked on runs they were not fitted on
(docs/model.md, "Checked on runs it was not fitted on"): for each study CSV, both are fitted to
the runs away from Table 4's point (0.8, 0.35) (`repose fit`, `repose diagnose --out`), then
predict the study's replicates at that point and Table 4's simulation column.

Usage: bench/extended_form_holdout.py build/release/server/repose [STUDY.csv ...]
(default: docs/data/study.csv docs/data/study-quick.csv)."""
import csv
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

TABLE4_SIM_DEG = {5: 36.95, 10: 37.33, 20: 39.12, 30: 41.43}  # the paper's Table 4


def predict(repose, model, mu_s, mu_r, rpm):
    out = subprocess.check_output([repose, "predict", "--model", model, "--mu-s", str(mu_s),
                                   "--mu-r", str(mu_r), "--rpm", str(rpm), "--json"])
    return json.loads(out)["aor_deg"]


def check(repose, path, tmp):
    rows = list(csv.DictReader(open(path)))
    at_point = [r for r in rows if abs(float(r["mu_s"]) - 0.8) < 1e-9
                and abs(float(r["mu_r"]) - 0.35) < 1e-9]
    train = [r for r in rows if r not in at_point]
    train_csv = tmp / (Path(path).stem + "-train.csv")
    with open(train_csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(train)
    models = {"eq. 3": tmp / "eq3.json", "extended": tmp / "extended.json"}
    subprocess.check_call([repose, "fit", str(train_csv), "--out", str(models["eq. 3"])],
                          stdout=subprocess.DEVNULL)
    subprocess.check_call([repose, "diagnose", str(train_csv), "--out", str(models["extended"])],
                          stdout=subprocess.DEVNULL)
    print(f"{path}: fitted to {len(train)} runs, {len(at_point)} held out at (0.8, 0.35)")
    for name, model in models.items():
        line = f"  {name:9s}"
        if at_point:
            res = [float(r["aor_deg"]) - predict(repose, str(model), 0.8, 0.35, float(r["rpm"]))
                   for r in at_point]
            line += (f" held-out RMSE {math.sqrt(sum(x * x for x in res) / len(res)):.2f} "
                     f"(bias {sum(res) / len(res):+.2f}) deg;")
        p = {rpm: predict(repose, str(model), 0.8, 0.35, rpm) for rpm in TABLE4_SIM_DEG}
        d = [p[r] - TABLE4_SIM_DEG[r] for r in TABLE4_SIM_DEG]
        level = sum(d) / len(d)
        scatter = math.sqrt(sum((x - level) ** 2 for x in d) / len(d))
        line += (f" Table 4 column: level {level:+.2f} deg, scatter about it {scatter:.2f} deg, "
                 f"rise 5-30 rpm {p[30] - p[5]:.2f} deg "
                 f"(Table 4: {TABLE4_SIM_DEG[30] - TABLE4_SIM_DEG[5]:.2f})")
        print(line)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    studies = sys.argv[2:] or ["docs/data/study.csv", "docs/data/study-quick.csv"]
    with tempfile.TemporaryDirectory() as d:
        for path in studies:
            check(sys.argv[1], path, Path(d))


if __name__ == "__main__":
    main()
