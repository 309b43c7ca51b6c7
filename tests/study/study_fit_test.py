#!/usr/bin/env python3
"""Refits the committed study (docs/data/study.csv) with `repose fit` and checks every coefficient
and standard error against the table docs/study.md reports, to the digits printed there, and the
number of runs. Fails if the data, the fit or the page changes without the others.

Usage: study_fit_test.py REPOSE SOURCE_DIR"""
import json
import re
import subprocess
import sys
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


def main():
    repose, source = sys.argv[1], Path(sys.argv[2])
    csv_path = source / "docs" / "data" / "study.csv"
    page = (source / "docs" / "study.md").read_text()
    fit = json.loads(subprocess.run([repose, "fit", str(csv_path), "--json"], check=True,
                                    capture_output=True, text=True).stdout)
    rows = reported(page)
    failures = []
    if sorted(rows) != list("abcdef"):
        failures.append(f"docs/study.md's coefficient table has rows {sorted(rows)}, not a..f")
    for name, (value, stderr) in rows.items():
        for label, cell, got in (("value", value, fit["coefficients"][name]),
                                 ("stderr", stderr, fit["stderr"][name])):
            if abs(got - float(cell)) > printed_tolerance(cell) * 1.0001:
                failures.append(f"{name} {label}: refit gives {got:.6g}, docs/study.md says {cell}")
    runs = sum(1 for _ in open(csv_path)) - 1
    if f"n = {fit['n']}," not in page or fit["n"] != runs:
        failures.append(f"the refit used n = {fit['n']} of {runs} rows; docs/study.md must say "
                        f"'n = {fit['n']},'")
    for f in failures:
        print("FAIL: " + f)
    if not failures:
        print(f"ok: {fit['n']} runs refit to the coefficients docs/study.md reports "
              f"(chi2/dof {fit['chi2_dof']:.2f})")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
