#!/usr/bin/env python3
"""Issue 34 at the command line: `repose run` without a preset is refused listing the presets
and their cost (it ran a 9-minute quick job), the CLI's ranges and range messages are the
API's (quantities/input_ranges.hpp: mu_s up to 10, was 2 in `repose predict`), the drum is
--drum-diameter-m (--diameter-m kept as a deprecated alias), and a calibration from one
measurement warns that nothing tests it. Usage: cli_inputs_test.py path/to/repose"""
import json
import os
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
