#!/usr/bin/env python3
"""The drum study's report (issue 16): refits the study CSV with `repose fit`, and prints the
tables docs/study.md holds (coefficients with standard errors next to the paper's, what the
design identifies, chi2/dof with each run's error and with the seed scatter, replicates,
Table 4, cost), and writes the paper's Fig. 6 and Fig. 7 for the study as SVG.

Usage: study_report.py REPOSE STUDY_CSV [--results-json F --jobs-json F] [--svg-dir DIR [--svg-prefix P]]
           [--table4 CSV] [--paper-rate PS_PER_S] [--cluster-cores N]

STUDY_CSV is `GET /v1/results?preset=...` as CSV (the `repose fit` format). The JSON files are
`GET /v1/results` and `GET /v1/jobs` as JSON; they add the cost and the seeds. Standard library only."""
import argparse
import csv
import json
import math
import statistics
import subprocess
import tempfile
from collections import defaultdict
from pathlib import Path

from svg_figure import Figure

PAPER = {"a": 19.07, "b": 0.82, "c": 0.11, "d": 0.35, "e": 0.02, "f": 1.37}
NAMES = "abcdef"
D_M, G = 0.14, 9.81


def froude(rpm, d=D_M):
    w = rpm * 2 * math.pi / 60
    return math.sqrt(w * w * d / (2 * G))


def eq3(k, fr, ms, mr):
    return k["a"] * (1 + k["b"] * fr) * (
        1 + k["f"] * ms * ms * (mr + k["c"]) / ((ms * ms + k["e"]) * (mr + k["d"])))


def fit(repose, csv_path, *extra):
    out = subprocess.run([repose, "fit", str(csv_path), "--json", *extra], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def predict(repose, model_file, ms, mr, rpm):
    out = subprocess.run([repose, "predict", "--mu-s", str(ms), "--mu-r", str(mr), "--rpm",
                          str(rpm), "--model", str(model_file), "--json"], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def read_rows(path):
    with open(path) as f:
        # The identity columns (warm_start, spec_hash, engine_version) stay text.
        text = ("source", "preset", "warm_start", "spec_hash", "engine_version")
        return [{k: (float(v) if k not in text else v) for k, v in r.items()}
                for r in csv.DictReader(f)]


def replicate_groups(rows, min_size=3):
    groups = defaultdict(list)
    for r in rows:
        groups[(r["mu_s"], r["mu_r"], r["rpm"])].append(r)
    return {k: v for k, v in sorted(groups.items()) if len(v) >= min_size}


def seed_sd_by_rpm(groups):
    """rpm -> seed-to-seed sd of a run's mean, from the replicate groups (one per speed)."""
    return {k[2]: statistics.stdev(r["aor_deg"] for r in v) for k, v in groups.items()}


def seed_sd_at(table, rpm):
    """Linear in rpm between the replicate speeds, constant beyond them."""
    speeds = sorted(table)
    if rpm <= speeds[0]:
        return table[speeds[0]]
    if rpm >= speeds[-1]:
        return table[speeds[-1]]
    for lo, hi in zip(speeds, speeds[1:]):
        if lo <= rpm <= hi:
            t = (rpm - lo) / (hi - lo)
            return table[lo] + t * (table[hi] - table[lo])


def coefficient_table(study, seed_fit):
    k, se = study["coefficients"], study["stderr"]
    cov = study["covariance"]
    print("| coefficient | paper (1600 MercuryDPM runs) | this study | stderr | "
          "(study - paper) / stderr | stderr, seed-scatter weights | strongest correlation |")
    print("|---|---|---|---|---|---|---|")
    for i, n in enumerate(NAMES):
        corr = [(cov[i][j] / math.sqrt(cov[i][i] * cov[j][j]), NAMES[j])
                for j in range(6) if j != i]
        c, other = max(corr, key=lambda t: abs(t[0]))
        print(f"| {n} | {PAPER[n]:g} | {k[n]:.4g} | {se[n]:.2g} | "
              f"{(k[n] - PAPER[n]) / se[n]:+.1f} | {seed_fit['stderr'][n]:.2g} | "
              f"{c:+.2f} with {other} |")
    print()
    print(f"- n = {study['n']}, dof = {study['dof']}; weighted by each run's `aor_sd_deg`: "
          f"chi2/dof = {study['chi2_dof']:.2f}; rmse {study['rmse_deg']:.3f} deg; "
          f"stderr scaled by sqrt(chi2/dof): {study['stderr_scaled']}; regularised: "
          f"{study['regularised']}; at bound: {study['at_bound'] or 'none'}")
    print(f"- weighted by the measured seed scatter instead: chi2/dof = "
          f"{seed_fit['chi2_dof']:.2f}")


def identification(study):
    k, se = study["coefficients"], study["stderr"]
    ok = [n for n in NAMES if abs(se[n] / k[n]) < 0.5] if all(k[n] for n in NAMES) else []
    print("- identified (stderr under half the value): " + (", ".join(ok) or "none"))
    weak = [f"{n} ({se[n] / abs(k[n]):.0%})" for n in NAMES if n not in ok]
    print("- not identified: " + (", ".join(weak) or "none"))


def residual_table(study, rows, count=6):
    """The runs the fit misses most, in units of their own error."""
    k = study["coefficients"]
    scored = []
    for r in rows:
        resid = r["aor_deg"] - eq3(k, froude(r["rpm"]), r["mu_s"], r["mu_r"])
        scored.append((abs(resid) / max(r["aor_sd_deg"], 0.1), resid, r))
    scored.sort(key=lambda t: -t[0])
    print("| mu_s | mu_r | rpm | simulated [deg] | residual [deg] | residual / aor_sd_deg |")
    print("|---|---|---|---|---|---|")
    for z, resid, r in scored[:count]:
        print(f"| {r['mu_s']:.3f} | {r['mu_r']:.3f} | {r['rpm']:.1f} | {r['aor_deg']:.2f} | "
              f"{resid:+.2f} | {resid / max(r['aor_sd_deg'], 0.1):+.1f} |")
    print()
    for key in ("mu_s", "mu_r"):
        for label, keep in ((f"{key} < 0.15", lambda r: r[key] < 0.15),
                            (f"{key} >= 0.15", lambda r: r[key] >= 0.15)):
            group = [(froude(t[2]["rpm"]), t[1]) for t in scored if keep(t[2])]
            if len(group) < 3:
                continue
            fx = statistics.mean(x for x, _ in group)
            fy = statistics.mean(y for _, y in group)
            slope = sum((x - fx) * (y - fy) for x, y in group) / sum((x - fx) ** 2 for x, _ in group)
            rms = math.sqrt(statistics.mean(y * y for _, y in group))
            print(f"- {label}: {len(group)} runs, rms residual {rms:.2f} deg, residual slope "
                  f"against Fr {slope:+.1f} deg per unit Fr")


def replicate_table(groups):
    print("| mu_s | mu_r | rpm | runs | mean of means [deg] | seed-to-seed sd [deg] | "
          "mean aor_sd_deg (each run's own estimate) [deg] | series std [deg] |")
    print("|---|---|---|---|---|---|---|---|")
    for (ms, mr, rpm), v in groups.items():
        means = [r["aor_deg"] for r in v]
        own = statistics.mean(r["aor_sd_deg"] for r in v)
        std = ", ".join(f"{r['aor_std_deg']:.2f}" for r in v) if "aor_std_deg" in v[0] else "-"
        print(f"| {ms:g} | {mr:g} | {rpm:g} | {len(v)} | {statistics.mean(means):.2f} | "
              f"{statistics.stdev(means):.2f} | {own:.2f} | {std} |")


def table4(repose, model_file, table4_csv, study_rows):
    with open(table4_csv) as f:
        rows = list(csv.DictReader(f))
    print("| rpm | Fr | this study's fit [deg] (95 % CI) | this study's runs at the point [deg] | "
          "Table 4 simulation | Table 4 fit model | paper's printed coefficients | measured |")
    print("|---|---|---|---|---|---|---|---|")
    err = defaultdict(list)
    for r in rows:
        rpm = float(r["rpm"])
        p = predict(repose, model_file, 0.8, 0.35, rpm)
        printed = eq3(PAPER, froude(rpm), 0.8, 0.35)
        meas = float(r["experiment_aor_deg"])
        runs = [x["aor_deg"] for x in study_rows
                if (x["mu_s"], x["mu_r"], x["rpm"]) == (0.8, 0.35, rpm)]
        own = (f"{statistics.mean(runs):.2f} ({len(runs)} seeds)" if runs else "-")
        if runs:
            err["this study's runs"].append(statistics.mean(runs) - meas)
        print(f"| {rpm:g} | {p['froude']:.4f} | {p['aor_deg']:.2f} ({p['ci95_deg'][0]:.2f}-"
              f"{p['ci95_deg'][1]:.2f}) | {own} | {float(r['simulation_aor_deg']):.2f} +- "
              f"{float(r['simulation_sd_deg']):.2f} | {float(r['fit_model_aor_deg']):.2f} | "
              f"{printed:.2f} | {meas:.2f} +- {float(r['experiment_sd_deg']):.2f} |")
        err["this study's fit"].append(p["aor_deg"] - meas)
        err["Table 4 simulation"].append(float(r["simulation_aor_deg"]) - meas)
        err["Table 4 fit model"].append(float(r["fit_model_aor_deg"]) - meas)
        err["printed coefficients"].append(printed - meas)
    print()
    print("RMSE against the measured points: " + "; ".join(
        f"{k} {math.sqrt(statistics.mean(e * e for e in v)):.2f} deg ({len(v)} points)"
        for k, v in err.items()))


def cost(results, jobs, paper_rate, cores):
    seeds = {j["id"]: j["inputs"].get("seed") for j in jobs}
    wall = sum(r["wall_time_s"] or 0 for r in results)
    steps = sum((r["wall_time_s"] or 0) * (r["particle_steps_per_s"] or 0) for r in results)
    sim = sum(r["steady_to_s"] or 0 for r in results)
    fills = len({seeds.get(r["job_id"]) for r in results})
    n = statistics.mean(r["n_particles"] for r in results if r["n_particles"])
    print(f"- {len(results)} runs, {fills} fills (seeds), mean {n:.0f} particles: "
          f"{steps:.3g} particle-steps, {wall / 3600:.2f} h of one thread ({wall:.0f} s), "
          f"{sim:.0f} s of drum rotation simulated (mean {sim / len(results):.1f} s a run)")
    if paper_rate:
        paper_n, dt = 25860, 0.1 / 4089
        per_run = 30.0 * paper_n / dt
        print(f"- one paper-fidelity run (25,860 particles, 30 s at dt = {dt:.4g} s): "
              f"{per_run:.3g} particle-steps = {per_run / paper_rate / 3600:.1f} h of one thread "
              f"at {paper_rate:.3g} particle-steps/s")
        for label, runs, ps in (
                ("these runs at paper fidelity (the same simulated seconds)", len(results),
                 sim * paper_n / dt),
                ("the paper's 1600 runs of 30 s", 1600, 1600 * per_run)):
            h = ps / paper_rate / 3600
            waves = math.ceil(runs / cores)
            print(f"- {label}: {ps:.3g} particle-steps = {h:.0f} h of one thread; {h / 2:.0f} h on "
                  f"this 2-core machine; about {waves * h / runs:.1f} h on {cores} cores "
                  f"({waves} wave(s) of one run per core)")


def band_curve(repose, model_file, xs, point):
    lo, hi, mid = [], [], []
    for x in xs:
        p = predict(repose, model_file, *point(x))
        mid.append(p["aor_deg"])
        lo.append(p["ci95_deg"][0])
        hi.append(p["ci95_deg"][1])
    return mid, lo, hi


def figures(repose, model_file, study, rows, svg_dir, prefix, rpm=20.0, ms0=0.8, mr0=0.35):
    """Fig. 6 (AoR against mu_s at mu_r = mr0) and Fig. 7 (against mu_r at mu_s = ms0), both at
    `rpm`. Each run is drawn as a partial residual: its own residual from the fit added to the
    curve at its mu_s (Fig. 6) or mu_r (Fig. 7); runs within 0.1 of the fixed value are filled."""
    k = study["coefficients"]
    fr = froude(rpm)
    xs = [0.02 + i * 0.98 / 60 for i in range(61)]
    specs = [("fig6", "mu_s [-]", "mu_s", lambda x: (x, mr0, rpm), "mu_r", mr0,
              f"AoR against mu_s at mu_r = {mr0:g}, {rpm:g} rpm (paper Fig. 6)"),
             ("fig7", "mu_r [-]", "mu_r", lambda x: (ms0, x, rpm), "mu_s", ms0,
              f"AoR against mu_r at mu_s = {ms0:g}, {rpm:g} rpm (paper Fig. 7)")]
    for name, xlabel, xkey, point, fixed_key, fixed, title in specs:
        mid, lo, hi = band_curve(repose, model_file, xs, point)
        paper = [eq3(PAPER, fr, *point(x)[:2]) for x in xs]
        near, far = ([], []), ([], [])
        for r in rows:
            resid = r["aor_deg"] - eq3(k, froude(r["rpm"]), r["mu_s"], r["mu_r"])
            x = r[xkey]
            y = eq3(k, fr, *point(x)[:2]) + resid
            (near if abs(r[fixed_key] - fixed) <= 0.1 else far)[0].append(x)
            (near if abs(r[fixed_key] - fixed) <= 0.1 else far)[1].append(y)
        ys = mid + paper + near[1] + far[1]
        f = Figure(title, xlabel, "AoR [deg]", (0, 1.0),
                   (math.floor(min(ys) / 5) * 5, math.ceil(max(ys) / 5) * 5), legend_at="bottom")
        f.band(xs, lo, hi, "#1f77b4")
        f.line(xs, mid, "#1f77b4", "this study's fit (95 % CI of the mean)")
        f.line(xs, paper, "#888", "paper's printed coefficients", dash="6 4")
        f.points(*far, "#d62728", f"runs, {fixed_key} further than 0.1 (partial residual)",
                 hollow=True)
        f.points(*near, "#d62728", f"runs within 0.1 of {fixed_key} = {fixed:g}")
        (Path(svg_dir) / f"{prefix}-{name}.svg").write_text(f.svg())


def main():
    p = argparse.ArgumentParser()
    p.add_argument("repose")
    p.add_argument("study_csv")
    p.add_argument("--results-json")
    p.add_argument("--jobs-json")
    p.add_argument("--svg-dir")
    p.add_argument("--svg-prefix", default="study", help="figure files PREFIX-fig6.svg, -fig7.svg")
    p.add_argument("--table4", default=str(Path(__file__).resolve().parents[2] /
                                           "shared/reference/table4_paper.csv"))
    p.add_argument("--paper-rate", type=float, help="paper preset, particle-steps/s, one thread")
    p.add_argument("--cluster-cores", type=int, default=512)
    args = p.parse_args()
    rows = read_rows(args.study_csv)
    study = fit(args.repose, args.study_csv)
    groups = replicate_groups(rows)
    with tempfile.TemporaryDirectory() as tmp:
        model_file = Path(tmp) / "model.json"
        model_file.write_text(json.dumps(study))
        seed_fit = study
        if groups:
            sd = seed_sd_by_rpm(groups)
            seeded = Path(tmp) / "seed-weights.csv"
            with open(args.study_csv) as src, open(seeded, "w", newline="") as dst:
                reader = csv.DictReader(src)
                writer = csv.DictWriter(dst, reader.fieldnames)
                writer.writeheader()
                for r in reader:
                    r["aor_sd_deg"] = f"{seed_sd_at(sd, float(r['rpm'])):.6g}"
                    writer.writerow(r)
            seed_fit = fit(args.repose, seeded, "--no-scale-stderr")
        print("## Coefficients\n")
        coefficient_table(study, seed_fit)
        identification(study)
        print("\n## Largest residuals\n")
        residual_table(study, rows)
        print("\n## Replicates\n")
        replicate_table(groups)
        print("\n## Table 4\n")
        table4(args.repose, model_file, args.table4, rows)
        if args.results_json and args.jobs_json:
            print("\n## Cost\n")
            results = json.loads(Path(args.results_json).read_text())["results"]
            jobs = json.loads(Path(args.jobs_json).read_text())["jobs"]
            cost(results, jobs, args.paper_rate, args.cluster_cores)
        if args.svg_dir:
            figures(args.repose, model_file, study, rows, args.svg_dir, args.svg_prefix)


if __name__ == "__main__":
    main()
