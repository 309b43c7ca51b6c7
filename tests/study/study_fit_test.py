#!/usr/bin/env python3
"""Refits the committed studies (docs/data/study-quick.csv and docs/data/study.csv) with
`repose fit` and checks every coefficient and standard error against the table docs/study.md
reports for each in its own section, to the digits printed there, and the number of runs (a
study still landing runs is stated as the fit of its first n rows); and recomputes the bridge's
learning-curve table from the committed runs; and checks the `paper` runs at Table 4's four
speeds against the paper's table and docs/validation.md. Fails if the data, the fit or the page
changes without the others.

Usage: study_fit_test.py REPOSE SOURCE_DIR"""
import csv
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path


def printed_tolerance(cell):
    """Half a unit of the last printed digit of a number such as 19.48, 0.021 or 3.1e-05."""
    mantissa, _, exponent = cell.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 0.5 * 10 ** (-decimals) * 10 ** (int(exponent) if exponent else 0)


def reported(page):
    """name -> (value, stderr) cells from the coefficient table of docs/study.md."""
    rows = {}
    for line in page.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 4 and re.fullmatch(r"[a-f]", cells[0]) and re.fullmatch(r"[-+0-9.e]+", cells[2]):
            rows[cells[0]] = (cells[2], cells[3])
    return rows


def section(page, heading):
    """The text under `heading` (a whole heading line) up to the next heading of its level or
    above."""
    lines = page.splitlines()
    start = lines.index(heading)
    level = len(heading) - len(heading.lstrip("#"))
    end = next((i for i in range(start + 1, len(lines))
                if lines[i].startswith("#") and len(lines[i]) - len(lines[i].lstrip("#")) <= level),
               len(lines))
    return "\n".join(lines[start:end])


# (the study's CSV, the heading of the section holding its coefficient table)
STUDIES = (("study-quick.csv", "### The fit against the paper's coefficients"),
           ("study.csv", "## The `coarse` study: the bridge's cheap half"))


def check_study(repose, source, csv_name, heading, failures, tmp):
    """A study that is still landing runs appends them to its CSV: the section states the fit of
    the first n rows ("n = 62,"), and that is what is refit and compared."""
    csv_path = source / "docs" / "data" / csv_name
    page = section((source / "docs" / "study.md").read_text(), heading)
    stated = re.search(r"n = (\d+),", page)
    lines = csv_path.read_text().splitlines(keepends=True)
    n = int(stated[1]) if stated else len(lines) - 1
    if n > len(lines) - 1:
        failures.append(f"{csv_name}: docs/study.md states n = {n} but the file has "
                        f"{len(lines) - 1} rows")
        n = len(lines) - 1
    first = Path(tmp) / csv_name
    first.write_text("".join(lines[:n + 1]))
    fit = json.loads(subprocess.run([repose, "fit", str(first), "--json"], check=True,
                                    capture_output=True, text=True).stdout)
    rows = reported(page)
    where = f"docs/study.md '{heading}'"
    if sorted(rows) != list("abcdef"):
        failures.append(f"{where}: the coefficient table has rows {sorted(rows)}, not a..f")
    for name, (value, stderr) in rows.items():
        for label, cell, got in (("value", value, fit["coefficients"][name]),
                                 ("stderr", stderr, fit["stderr"][name])):
            if abs(got - float(cell)) > printed_tolerance(cell) * 1.0001:
                failures.append(f"{csv_name} {name} {label}: refit gives {got:.6g}, {where} "
                                f"says {cell}")
    if not stated or fit["n"] != n:
        failures.append(f"{csv_name}: the refit used n = {fit['n']} rows; {where} must say "
                        f"'n = {fit['n']},'")
    return fit


def check_bridge_figures(repose, source, failures):
    """`repose fit --bridge-from --json` names a fit's error figures as `repose diagnose --json`
    does (one name per quantity: loo_rmse_deg, free_parameters, ...), and its cross-validated RMSE
    is the one docs/study.md states for the bridge from eq. 3 on all the `quick` runs."""
    data = source / "docs" / "data"
    out = lambda *args: json.loads(subprocess.run([repose, *args, "--json"], check=True,
                                                  capture_output=True, text=True).stdout)
    bridge = out("fit", str(data / "study-quick.csv"), "--bridge-from", str(data / "study.csv"))
    diagnosis = out("diagnose", str(data / "study.csv"))
    for side in ("bridge", "direct"):
        if sorted(bridge["selection"][side]) != sorted(diagnosis["before"]):
            failures.append(f"fit --bridge-from: selection.{side} has keys "
                            f"{sorted(bridge['selection'][side])}, diagnose's figures "
                            f"{sorted(diagnosis['before'])}")
    stated = re.search(r"from eq\. 3 ([0-9.]+) deg \(a shift", (source / "docs" / "study.md").read_text())
    cv = bridge["selection"]["bridge"]["loo_rmse_deg"]
    if not stated or abs(cv - float(stated[1])) > printed_tolerance(stated[1]) * 1.0001:
        failures.append(f"fit --bridge-from: bridge loo_rmse_deg {cv:.4f}, docs/study.md says "
                        f"{stated[1] if stated else 'nothing'}")


def learning_curve(repose, results, shape):
    """{runs: (bridge mean, bridge worst, alone mean, alone worst)} of `repose fit RESULTS
    --bridge-from SHAPE --learning-curve 4,8,16,32 --repeats 40` (its text table)."""
    out = subprocess.run([repose, "fit", str(results), "--bridge-from", str(shape),
                          "--learning-curve", "4,8,16,32", "--repeats", "40"], check=True,
                         capture_output=True, text=True).stdout
    row = re.compile(r"^\s*(\d+)\s+40\s+([0-9.]+) \(\s*([0-9.]+)\) deg\s+([0-9.]+) \(\s*([0-9.]+)\) deg")
    return {int(m[1]): tuple(float(x) for x in m.groups()[1:])
            for m in map(row.match, out.splitlines()) if m}


def check_learning_curve(repose, source, failures, tmp):
    """The bridge's learning-curve table in docs/study.md, recomputed from the committed runs: the
    four cheap shapes (eq. 3 and its closed-loop extension, on the 58 `coarse` runs and on those
    plus the 16 interior ones, joined as the page's recipe joins them) and eq. 3 alone."""
    data = source / "docs" / "data"
    joined = Path(tmp) / "coarse-74.csv"
    interior = (data / "study-coarse-interior.csv").read_text().splitlines()[1:]
    joined.write_text((data / "study.csv").read_text() +
                      "".join(",".join(line.split(",")[:8]) + "\n" for line in interior))
    shapes = []
    for csv_path, name in ((data / "study.csv", "58"), (joined, "74")):
        extended = Path(tmp) / f"coarse-{name}-extended.json"
        subprocess.run([repose, "diagnose", str(csv_path), "--out", str(extended)], check=True,
                       capture_output=True)
        shapes.append((f"eq. 3, {name} runs", csv_path))
        shapes.append((f"extended, {name} runs", extended))
    page = (source / "docs" / "study.md").read_text()
    header = "| `quick` runs | bridge from `coarse` eq. 3, 58 runs |"
    if header not in page:
        failures.append("docs/study.md: no learning-curve table headed " + header)
        return
    lines = page[page.index(header):].splitlines()[2:6]
    cell = re.compile(r"\**([0-9.]+)\** \(([0-9.]+)\)")
    table = {int(l.split("|")[1]): [tuple(map(float, c)) for c in cell.findall(l)] for l in lines}
    def compare(what, runs, stated, computed):
        if computed is None or any(abs(c - s) > 0.0005 for c, s in zip(computed, stated)):
            failures.append(f"learning curve, {what}, {runs} runs: computed {computed}, "
                            f"docs/study.md says {stated}")

    # The page's columns: the four shapes in this order, then eq. 3 alone (the same from each).
    for column, (label, shape) in enumerate(shapes):
        curve = learning_curve(repose, data / "study-quick.csv", shape)
        for runs, stated in table.items():
            got = curve.get(runs)
            compare(f"bridge from {label}", runs, stated[column], got and got[0:2])
            if column == 0:
                compare("eq. 3 alone", runs, stated[4], got and got[2:4])


# Table 4 of the paper (../shared/seed/paper.txt), the simulation column at mu_s 0.8, mu_r 0.35:
# rpm -> AoR [deg].
TABLE4_SIMULATION = {5: 36.95, 10: 37.33, 20: 39.12, 30: 41.43}


def check_table4_paper(source, failures):
    """docs/data/table4-paper.csv (issue 31 item 5) holds one `paper` run at each of Table 4's four
    speeds, each within 1 deg of the paper's simulation column, and docs/validation.md's table
    prints each run's angle and its difference from the paper to the digit."""
    with open(source / "docs" / "data" / "table4-paper.csv", newline="") as f:
        rows = {round(float(r["rpm"])): (r["preset"], float(r["aor_deg"])) for r in csv.DictReader(f)}
    page = (source / "docs" / "validation.md").read_text()
    for rpm, expected in TABLE4_SIMULATION.items():
        if rpm not in rows or rows[rpm][0] != "paper":
            failures.append(f"table4-paper.csv: no `paper` run at {rpm} rpm")
            continue
        aor = rows[rpm][1]
        if abs(aor - expected) >= 1.0:
            failures.append(f"table4-paper.csv: {aor:.2f} deg at {rpm} rpm, not within 1 deg of "
                            f"Table 4's {expected}")
        row = f"| {rpm} | **{aor:.2f}** |"
        diff = f"| **{aor - expected:+.2f}** |"
        line = next((l for l in page.splitlines() if l.startswith(row)), None)
        if line is None or diff not in line:
            failures.append(f"docs/validation.md: no row '{row} ... {diff}' for table4-paper.csv")


def main():
    repose, source = sys.argv[1], Path(sys.argv[2])
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        fits = [(csv_name, check_study(repose, source, csv_name, heading, failures, tmp))
                for csv_name, heading in STUDIES]
        check_learning_curve(repose, source, failures, tmp)
    check_bridge_figures(repose, source, failures)
    check_table4_paper(source, failures)
    for f in failures:
        print("FAIL: " + f)
    if not failures:
        for csv_name, fit in fits:
            print(f"ok: {csv_name}: {fit['n']} runs refit to the coefficients docs/study.md "
                  f"reports (chi2/dof {fit['chi2_dof']:.2f})")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
