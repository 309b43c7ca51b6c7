#!/usr/bin/env python3
"""`repose predict --model URL` answers from the model the service fitted (issue 34 item 9): a
fresh `repose serve` imports the committed coarse study, refits, and the CLI's prediction from
GET /v1/model's URL equals GET /v1/predict's to the last digit, pinned versions included; an
unreachable URL or a refused query is refused input (exit 2) with a message naming the URL.
Usage: cli_service_model_test.py path/to/repose SOURCE_DIR"""
import json
import os
import subprocess
import sys
import tempfile
import time
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "hostile"))
from server_process import Server  # noqa: E402


def get(port, path):
    with urllib.request.urlopen(f"http://127.0.0.1:{port}{path}", timeout=10) as r:
        return json.load(r)


def main():
    repose, source = sys.argv[1], sys.argv[2]
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        server = Server(repose, tmp)
        server.start()
        try:
            with open(os.path.join(source, "docs", "data", "study.csv"), "rb") as f:
                req = urllib.request.Request(
                    f"http://127.0.0.1:{server.port}/v1/results/import?preset=coarse&source=study",
                    data=f.read(), headers={"Content-Type": "text/csv"}, method="POST")
                urllib.request.urlopen(req, timeout=30).read()
            deadline = time.monotonic() + 60
            while get(server.port, "/v1/model?preset=coarse")["version"] == 0:
                if time.monotonic() > deadline:
                    raise SystemExit("the import did not refit within 60 s")
                time.sleep(0.1)
            version = get(server.port, "/v1/model?preset=coarse")["version"]
            url = f"http://127.0.0.1:{server.port}/v1/model?preset=coarse"
            for rpm in (5, 20, 30):
                served = get(server.port,
                             f"/v1/predict?preset=coarse&mu_s=0.8&mu_r=0.35&rpm={rpm}")
                r = subprocess.run([repose, "predict", "--mu-s", "0.8", "--mu-r", "0.35",
                                    "--rpm", str(rpm), "--model", url, "--json"],
                                   capture_output=True, text=True, timeout=60)
                check(r.returncode == 0, f"predict --model URL at {rpm} rpm: {r.stderr}")
                if r.returncode == 0:
                    cli = json.loads(r.stdout)
                    check(cli["aor_deg"] == served["aor_deg"],
                          f"{rpm} rpm: CLI {cli['aor_deg']} != served {served['aor_deg']}")
                    check(cli["ci95_deg"] == served["ci95_deg"], f"{rpm} rpm: the CI differs")
            pinned = subprocess.run([repose, "predict", "--mu-s", "0.8", "--mu-r", "0.35",
                                     "--rpm", "20", "--model", url + "&model_version=0", "--json"],
                                    capture_output=True, text=True, timeout=60)
            paper = subprocess.run([repose, "predict", "--mu-s", "0.8", "--mu-r", "0.35",
                                    "--rpm", "20", "--json"],
                                   capture_output=True, text=True, timeout=60)
            check(pinned.returncode == 0 and paper.returncode == 0, "version=0 and paper run")
            if pinned.returncode == 0 and paper.returncode == 0:
                check(json.loads(pinned.stdout)["aor_deg"] == json.loads(paper.stdout)["aor_deg"],
                      "the pinned version 0 is the paper model")
            check(version >= 1, "the import refit")
            bad = subprocess.run([repose, "predict", "--mu-s", "0.8", "--mu-r", "0.35", "--rpm",
                                  "20", "--model", url.replace("coarse", "nosuch")],
                                 capture_output=True, text=True, timeout=60)
            check(bad.returncode == 2 and "HTTP 4" in bad.stderr,
                  f"a refused model query exits 2 with the status: {bad.returncode} {bad.stderr}")
        finally:
            server.stop()
        gone = subprocess.run([repose, "predict", "--mu-s", "0.8", "--mu-r", "0.35", "--rpm", "20",
                               "--model", f"http://127.0.0.1:{server.port}/v1/model"],
                              capture_output=True, text=True, timeout=60)
        check(gone.returncode == 2 and "cannot connect" in gone.stderr
              and f"127.0.0.1:{server.port}" in gone.stderr,
              f"an unreachable service exits 2 naming it: {gone.returncode} {gone.stderr}")

    for f in failures:
        print("FAIL:", f)
    print("cli service model:", "ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
