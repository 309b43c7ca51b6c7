#!/usr/bin/env python3
"""Issue 34 at the command line: `repose run` without a preset is refused listing the presets
and their cost (it ran a 9-minute quick job), the CLI's ranges and range messages are the
API's (quantities/input_ranges.hpp: mu_s up to 10, was 2 in `repose predict`), the drum is
--drum-diameter-m (--diameter-m kept as a deprecated alias), and a calibration from one
measurement warns that nothing tests it, and `repose run` prints its numbers to a few digits
with units and labels its spread (the series' std beside the mean's standard error). Usage: cli_inputs_test.py path/to/repose"""
import json
import os
import re
import subprocess
import sys
import tempfile


def run(repose, *args):
    return subprocess.run([repose, *args], capture_output=True, text=True, timeout=120)


def main():
    repose = sys.argv[1]
    failures = []

    def check(ok, what, result=None):
        if not ok:
            detail = "" if result is None else f" (exit {result.returncode}: {result.stderr.strip()}"\
                                                 f"{result.stdout.strip()[:300]})"
            failures.append(what + detail)

    with tempfile.TemporaryDirectory() as tmp:
        r = run(repose, "run", "--mu-s", "0.5", "--bed-cache", os.path.join(tmp, "beds"))
        check(r.returncode != 0, "run without a preset must fail", r)
        check("--preset is required" in r.stderr, "run names --preset", r)
        for preset in ("paper", "quick", "coarse", "tiny"):
            check(f"{preset} (" in r.stderr, f"run lists preset {preset} with its cost", r)
        check("particle-steps" in r.stderr, "run states each preset's cost", r)

        # `repose run`'s summary: "76680 steps of 3.912363067292645e-05 s" and "37.92 +- 2.7"
        # (the series' std, read as an uncertainty) before. Now each number to a few digits with
        # its unit, the spread labelled, and the standard error beside it; the printed numbers
        # are result.json's, and the standard error is the autocorrelated series' (about
        # window / tau independent samples: std / sem = sqrt(n_eff)).
        out = os.path.join(tmp, "run")
        r = run(repose, "run", "--preset", "tiny", "--mu-s", "0.5", "--mu-r", "0.1", "--rpm", "20",
                "--out", out, "--bed-cache", os.path.join(tmp, "beds"))
        check(r.returncode == 0, "repose run --preset tiny", r)
        if r.returncode == 0:
            res = json.load(open(os.path.join(out, "result.json")))
            text = r.stdout
            check("+-" not in text, "no bare +- in the run summary", r)
            check(f"AoR {res['aor_mean_deg']:.2f} deg, the mean over "
                  f"{res['steady_from_s']:.2f}-{res['steady_to_s']:.2f} s" in text,
                  "the mean AoR to 0.01 deg over its window", r)
            m = re.search(r"std of the series ([\d.]+) deg, standard error of the mean ([\d.]+) deg"
                          r" \(autocorrelation time ([\d.]+) s, about (\d+) independent samples\)",
                          text)
            check(m is not None, "the spread is labelled: std of the series, standard error", r)
            if m:
                std, sem, tau, n_eff = (float(g) for g in m.groups())
                check(abs(std - res["aor_std_deg"]) <= 0.051 * max(1, std)
                      and abs(sem - res["aor_sd_deg"]) <= 0.051 * max(0.1, sem),
                      f"printed std {std} and sem {sem} are result.json's to 2 digits", r)
                check(sem < std, "the mean's standard error is below the series' spread", r)
                window = res["steady_to_s"] - res["steady_from_s"]
                check(abs(n_eff - window / res["aor_tau_s"]) <= 0.2 * window / res["aor_tau_s"],
                      f"about window / tau = {window / res['aor_tau_s']:.0f} independent samples "
                      f"(printed {n_eff:.0f})", r)
            dt_us = res["dt_s"] * 1e6
            check(f"{res['steps']} rotation steps of {dt_us:.3g} us" in text,
                  "the time step in us to 3 digits", r)
            check(str(res["dt_s"]) not in text, "no 16-digit time step", r)
            check(f"{res['n_particles']} particles" in text and "kg/m^3" in text
                  and "particle-steps/s" in text, "particles, throughput, density with units", r)

        # run's (and bench's) spec flags read the same table: --help prints the range, a value
        # outside is refused with the API's wording before anything runs.
        r = run(repose, "run", "--help")
        check("--mu-s FLOAT:[0, 10]" in r.stdout and "--rpm FLOAT:[0.1, 200]" in r.stdout,
              "run --help prints the ranges of the one table", r)
        r = run(repose, "run", "--preset", "tiny", "--rpm", "300")
        check(r.returncode == 2 and "rpm = 300 is outside the allowed range [0.1, 200]" in r.stderr,
              "run refuses rpm 300 as the API does", r)

        r = run(repose, "predict", "--mu-s", "5", "--mu-r", "0.35", "--rpm", "20", "--json")
        check(r.returncode == 0, "predict takes mu_s 5 (the API's range [0, 10])", r)
        r = run(repose, "predict", "--mu-s", "11", "--mu-r", "0.35", "--rpm", "20")
        check(r.returncode != 0, "predict refuses mu_s 11", r)
        check("mu_s = 11 is outside the allowed range [0, 10]" in r.stderr,
              "predict words the range error as the API does", r)
        new = run(repose, "predict", "--mu-s", "0.8", "--mu-r", "0.35", "--rpm", "20",
                  "--drum-diameter-m", "0.2", "--json")
        old = run(repose, "predict", "--mu-s", "0.8", "--mu-r", "0.35", "--rpm", "20",
                  "--diameter-m", "0.2", "--json")
        check(new.returncode == 0 and old.returncode == 0, "--drum-diameter-m and its alias", new)
        if new.returncode == 0 and old.returncode == 0:
            a, b = json.loads(new.stdout), json.loads(old.stdout)
            check(a["drum_diameter_m"] == 0.2 and a["aor_deg"] == b["aor_deg"],
                  "--diameter-m means --drum-diameter-m")
            check(a.get("outside_domain") == ["drum_diameter_m"],
                  "predict names what lies outside the domain", new)
            # Issue 34 item 7: what the 0.2 m prediction rests on (docs/scale-up.md): the 0.14 m
            # drum at the speed with the same Fr, 20 sqrt(0.2 / 0.14) rpm.
            s = a.get("scale_up") or {}
            check(s.get("basis") == "froude_similarity"
                  and s.get("extrapolated") == ["drum_diameter_m"]
                  and abs(s.get("model_drum_rpm", 0) - 20 * (0.2 / 0.14) ** 0.5) < 1e-9,
                  "predict --json says the scale-up rests on Froude similarity", new)
        r = run(repose, "predict", "--mu-s", "0.8", "--mu-r", "0.35", "--rpm", "10",
                "--drum-diameter-m", "0.5", "--particle-d50-m", "0.0009")
        check(r.returncode == 0 and "scale-up: Froude similarity" in r.stdout
              and "D/d50 30.95 in the runs, 555.6 here" in r.stdout
              and "warning: extrapolated in drum_diameter_m and in d_over_d50" in r.stdout,
              "predict prints the scale-up and its warning", r)
        r = run(repose, "predict", "--mu-s", "0.8", "--mu-r", "0.35", "--rpm", "20", "--json")
        check(r.returncode == 0 and json.loads(r.stdout).get("scale_up", 0) is None,
              "the model's own drum scales nothing", r)

        # One exit status per kind of outcome, whatever the subcommand (server/main.cpp): 2 for
        # refused input, whether CLI11 or the command refused it; 1 for a failed answer.
        refused = [("predict", "--mu-s", "11", "--mu-r", "0.35", "--rpm", "20"),
                   ("predict", "--mu-s", "x", "--mu-r", "0.35", "--rpm", "20"),
                   ("predict", "--mu-r", "0.35", "--rpm", "20"),
                   ("fit", os.path.join(tmp, "missing.csv")),
                   ("predict", "--mu-s", "0.8", "--mu-r", "0.35", "--rpm", "20", "--nope"),
                   ("no-such-command",)]
        for args in refused:
            r = run(repose, *args)
            check(r.returncode == 2, f"refused input {' '.join(args[:3])}... exits 2", r)
            sub = args[0] if args[0] != "no-such-command" else ""
            check(r.stderr.startswith(f"repose {sub}".rstrip() + ":"),
                  f"the message of {' '.join(args[:3])}... starts with 'repose {sub}:'", r)
        r = run(repose, "calibrate", "--target-aor-deg", "60", "--mu-s", "0.8", "--mu-r", "0.35")
        check(r.returncode == 1, "an unreachable target AoR exits 1", r)
        check(r.stderr.startswith("repose calibrate: no speed gives 60 deg at mu_s 0.8, mu_r 0.35")
              and " rpm" in r.stderr, "an unreachable target says what is reachable", r)

        # `fit` says what its chi2/dof means: eq. 3's speed factor through four points on a line
        # in Fr (chi2 ~ 0 on 2 dof) fits; the same points 1 deg apart with 0.1 deg errors do not.
        for name, aors, words in (("line.csv", (37.0, 37.9, 39.5, 41.6), "fits within"),
                                  ("zigzag.csv", (37.0, 39.9, 37.5, 41.6), "misses an effect")):
            path = os.path.join(tmp, name)
            with open(path, "w") as f:
                f.write("rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n")
                for rpm, aor in zip((5, 10, 20, 30), aors):
                    f.write(f"{rpm},0.8,0.35,{aor},0.1\n")
            r = run(repose, "fit", path, "--fix", "c", "d", "e", "f")
            check(r.returncode == 0 and f"chi2/dof: " in r.stdout and words in r.stdout,
                  f"fit on {name} explains its chi2/dof with '{words}'", r)

        one = os.path.join(tmp, "one.csv")
        with open(one, "w") as f:
            f.write("rpm,aor_deg,aor_sd_deg\n10,38,0.5\n")
        r = run(repose, "calibrate", one, "--json")
        check(r.returncode == 0, "calibrate from one measurement", r)
        if r.returncode == 0:
            warnings = json.loads(r.stdout).get("warnings", [])
            check(len(warnings) == 1 and warnings[0].startswith("dof 0"),
                  "a calibration from one measurement warns", r)

    for f in failures:
        print("FAIL:", f)
    print("cli inputs:", "ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
