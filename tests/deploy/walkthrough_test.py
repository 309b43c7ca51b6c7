#!/usr/bin/env python3
"""Runs docs/walkthrough.md as printed: every ```sh block in order, in one bash session in an
empty folder, against a fresh `repose serve` (the page's 127.0.0.1:8080 replaced by the test
server's port, the binary's folder first on PATH for the `repose` lines), and checks what each
step prints: the answers' keys and the values the page quotes, against expectations of their
own where there are any (the calibrated mu_r contains the paper's 0.35; the adopted refit is the
weighted least-squares line of eq. 3 through the four rows, computed here; the plant prediction
is the model drum's at the speed with the same Froude number). Standard library only.

Usage: walkthrough_test.py PATH/TO/repose"""
import json
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from curl_session import start_server  # noqa: E402  (the same fresh server as the README's)

ROOT = Path(__file__).resolve().parents[2]
MARK = "@@walkthrough-block"
G = 9.81


def blocks():
    text = (ROOT / "docs" / "walkthrough.md").read_text()
    return re.findall(r"```sh\n(.*?)```\n", text, re.S)


def froude(rpm, d):
    w = 2 * math.pi * rpm / 60
    return math.sqrt(w * w * d / (2 * G))


def eq3_friction(mu_s, mu_r, c=0.11, d=0.35, e=0.02, f=1.37):
    """The paper's friction factor P(mu_s, mu_r) of eq. 3 (its printed c, d, e, f)."""
    return 1 + f * mu_s ** 2 * (mu_r + c) / ((mu_s ** 2 + e) * (mu_r + d))


def wls_line(xs, ys, sds):
    """Weighted least squares y = A + B x; returns (A, B)."""
    w = [1 / s ** 2 for s in sds]
    sw, sx, sy = sum(w), sum(wi * x for wi, x in zip(w, xs)), sum(wi * y for wi, y in zip(w, ys))
    sxx = sum(wi * x * x for wi, x in zip(w, xs))
    sxy = sum(wi * x * y for wi, x, y in zip(w, xs, ys))
    b = (sw * sxy - sx * sy) / (sw * sxx - sx * sx)
    return (sy - b * sx) / sw, b


def json_lines(out):
    found = []
    for line in out.splitlines():
        if line.startswith("{"):
            found.append(json.loads(line))
    return found


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    binary = os.path.abspath(sys.argv[1])
    sh = blocks()
    if len(sh) < 7:
        sys.exit(f"walkthrough: docs/walkthrough.md has {len(sh)} sh blocks, expected 7")
    with tempfile.TemporaryDirectory() as tmp:
        proc, port = start_server(binary, Path(tmp))
        work = Path(tmp) / "work"
        work.mkdir()
        try:
            script = "".join(f"echo {MARK}\n{b}" for b in sh)
            script = script.replace("127.0.0.1:8080", f"127.0.0.1:{port}")
            env = dict(os.environ, PATH=os.path.dirname(binary) + os.pathsep + os.environ["PATH"])
            run = subprocess.run(["bash", "-euo", "pipefail", "-c", script], capture_output=True,
                                 text=True, timeout=600, cwd=work, env=env)
        finally:
            proc.send_signal(signal.SIGTERM)
            proc.wait(timeout=30)
    if run.returncode != 0:
        sys.exit(f"walkthrough: the page's commands failed ({run.returncode}):\n{run.stderr}\n"
                 f"{run.stdout[-2000:]}")
    outs = run.stdout.split(MARK + "\n")[1:]
    if len(outs) != len(sh):
        sys.exit(f"walkthrough: {len(outs)} blocks printed, the page has {len(sh)}")
    problems = []

    def check(ok, what):
        if not ok:
            problems.append(what)

    measure, upload, diagnose, cli, calibrate, adopt, predict = outs[:7]
    check(measure.strip() == "5", f"1. the table has a header and 4 rows: {measure!r}")

    u = json_lines(upload)
    check(u == [{"name": "table4", "n": 4, "covariates": ["drum_length_m", "fill_fraction"],
                 "labels": ["source"]}], f"2. upload: {upload!r}")

    d = json_lines(diagnose)
    check(len(d) == 1, f"3. one JSON line: {diagnose!r}")
    if d:
        d = d[0]
        # The serving model (version 0, the paper's printed eq. 3) against Table 4, computed
        # here: residuals measured - model, their mean the bias.
        rows = [(5, 37.25, 0.33), (10, 37.94, 1.40), (20, 40.28, 0.67), (30, 42.71, 0.91)]
        p = eq3_friction(0.8, 0.35)
        model = [19.07 * (1 + 0.82 * froude(r, 0.14)) * p for r, _, _ in rows]
        res = [y - m for (_, y, _), m in zip(rows, model)]
        bias = sum(res) / 4
        rmse = math.sqrt(sum(r * r for r in res) / 4)
        check(d["model_version"] == 0 and abs(d["bias_deg"] - bias) <= 0.006
              and abs(d["rmse_deg"] - rmse) <= 0.006,
              f"3. bias {d['bias_deg']} and rmse {d['rmse_deg']} are the paper model's on "
              f"Table 4 ({bias:.3f}, {rmse:.3f})")
        check(d["effects"] == 0 and d["action"] == "none" and d["chi2_p_value"] > 0.05,
              f"3. the model agrees with Table 4, nothing to adopt: {d}")
        check("POST /v1/calibrate" in diagnose and "POST /v1/model/extend" in diagnose,
              "3. the advice names the calibration and the refit")
    check(cli.startswith("diagnosis of 4 measurements against baseline 'paper'")
          and "bias -0.38" in cli, f"3b. the CLI's diagnosis: {cli!r}")

    c = json_lines(calibrate)
    if not c:
        problems.append(f"4. no JSON: {calibrate!r}")
    else:
        c = c[0]
        check(c["found"] and c["n"] == 4 and c["dof"] == 3 and c["mu_s"] == 0.8
              and c["warnings"] == [], f"4. calibration: {c}")
        lo, hi = c["mu_r_95"]
        check(lo <= 0.35 <= hi and lo < c["mu_r"] < hi,
              f"4. the calibrated mu_r interval {lo}-{hi} holds the paper's 0.35")
        # Its friction factor is the one that fits the rows' level with the paper's speed part.
        ys = [y / (19.07 * (1 + 0.82 * froude(r, 0.14))) for r, y, _ in rows]
        ws = [(19.07 * (1 + 0.82 * froude(r, 0.14)) / s) ** 2 for r, _, s in rows]
        p_fit = sum(w * y for w, y in zip(ws, ys)) / sum(ws)
        check(abs(c["friction_factor"] - p_fit) <= 0.002,
              f"4. friction factor {c['friction_factor']} (weighted mean level {p_fit:.4f})")

    a = json_lines(adopt)
    check(len(a) == 2, f"5. two JSON lines: {adopt!r}")
    if len(a) == 2:
        check(a[0] == {"adopted": "refit", "model_version": 1}, f"5. adopted: {a[0]}")
        # The refit frees a and b of eq. 3 with P fixed: AoR = a P + a b P Fr, a weighted line.
        frs = [froude(r, 0.14) for r, _, _ in rows]
        big_a, big_b = wls_line(frs, [y for _, y, _ in rows], [s for _, _, s in rows])
        a_fit, b_fit = big_a / p, big_b / big_a
        check(a[1]["version"] == 1 and abs(a[1]["a"] - a_fit) <= 0.002
              and abs(a[1]["b"] - b_fit) <= 0.002,
              f"5. the adopted a, b {a[1]} are the weighted line's ({a_fit:.4f}, {b_fit:.4f})")

    q = json_lines(predict)
    if not q:
        problems.append(f"6. no JSON: {predict!r}")
    elif len(a) == 2:
        q = q[0]
        same_fr_rpm = 10 * math.sqrt(0.5 / 0.14)
        fr = froude(10, 0.5)
        expect = a_fit * (1 + b_fit * fr) * eq3_friction(0.8, 0.346)
        check(q["model_version"] == 1 and abs(q["aor_deg"] - expect) <= 0.006,
              f"6. the plant AoR {q['aor_deg']} is the adopted model's at Fr {fr:.4f} "
              f"({expect:.3f})")
        check(abs(q["froude"] - fr) < 1e-4 and abs(q["model_drum_rpm"] - same_fr_rpm) <= 0.006,
              f"6. Fr {q['froude']} and the model drum's speed {q['model_drum_rpm']}")
        check(q["extrapolated"] == ["drum_diameter_m", "d_over_d50"]
              and abs(q["model_d_over_d50"] - 0.14 / (5 * 0.9046e-3)) <= 0.06
              and abs(q["d_over_d50"] - 0.5 / 0.0009) <= 0.06,
              f"6. scale-up: {q}")

    # The page quotes what it prints: each "# {...}" comment line under a block is that block's
    # output with its numbers.
    for i, (block, out) in enumerate(zip(sh, outs), 1):
        quoted = [l[2:] for l in block.splitlines() if l.startswith("# {")]
        printed = [l for l in out.splitlines() if l.startswith("{")]
        for want, got in zip(quoted, printed):
            if ".." in want:  # an elided value: compare the keys only
                check(list(json.loads(got)) == re.findall(r'"(\w+)":', want),
                      f"block {i}: keys differ\n  page:    {want}\n  printed: {got}")
            else:
                check(json.loads(want) == json.loads(got),
                      f"block {i}: the page quotes\n  {want}\nbut it printed\n  {got}")
    if problems:
        sys.exit("walkthrough: FAIL\n" + "\n".join(problems))
    print(f"walkthrough: ok, {len(sh)} blocks of docs/walkthrough.md")


if __name__ == "__main__":
    main()
