#!/usr/bin/env python3
"""The generated Python client and the plant example against a fresh `repose serve`:
1. examples/generate_client.py run on the served /openapi.json must reproduce
   examples/repose_client.py byte for byte (else the document changed: regenerate it);
2. examples/plant_optimiser.py must print an rpm and AoRs that the paper's eq. 3, computed here
   independently, confirms;
3. the client raises ApiError with the service's code and field for an error answer, and
   ServiceUnreachable (an ApiError) naming the URL when nothing answers, which the example
   prints as one line before exiting 1.
Standard library only.

Usage: client_check.py PATH/TO/repose"""
import difflib
import math
import re
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def eq3(mu_s, mu_r, rpm, d=0.14):
    """The paper's eq. 3 with its printed coefficients (model version 0)."""
    a, b, c, dd, e, f, g = 19.07, 0.82, 0.11, 0.35, 0.02, 1.37, 9.81
    w = rpm * 2 * math.pi / 60
    fr = math.sqrt(w * w * d / (2 * g))
    return a * (1 + b * fr) * (1 + f * mu_s**2 * (mu_r + c) / ((mu_s**2 + e) * (mu_r + dd)))


def rpm_for(target, mu_s, mu_r, d=0.14):
    """eq. 3 solved for the speed: Fr = (AoR / (a P) - 1) / b, w = Fr sqrt(2 g / D)."""
    a, b, c, dd, e, f, g = 19.07, 0.82, 0.11, 0.35, 0.02, 1.37, 9.81
    p = 1 + f * mu_s**2 * (mu_r + c) / ((mu_s**2 + e) * (mu_r + dd))
    fr = (target / (a * p) - 1) / b
    return fr * math.sqrt(2 * g / d) * 60 / (2 * math.pi)


def start_server(binary, state):
    log = open(state / "serve.log", "w+")
    proc = subprocess.Popen([binary, "serve", "--db", str(state / "repose.db"), "--port", "0"],
                            stdout=log, stderr=subprocess.STDOUT)
    deadline = time.time() + 30
    while time.time() < deadline:
        log.seek(0)
        found = re.search(r"listening on http://127\.0\.0\.1:(\d+)", log.read())
        if found:
            return proc, f"http://127.0.0.1:{found.group(1)}"
        if proc.poll() is not None:
            break
        time.sleep(0.1)
    proc.kill()
    log.seek(0)
    sys.exit("client check: the server did not start:\n" + log.read()[-2000:])


def check_generated(url, failures):
    fresh = subprocess.run([sys.executable, str(EXAMPLES / "generate_client.py"), "--url", url],
                           check=True, capture_output=True, text=True).stdout
    committed = (EXAMPLES / "repose_client.py").read_text()
    if fresh != committed:
        diff = "".join(difflib.unified_diff(committed.splitlines(True), fresh.splitlines(True),
                                            "examples/repose_client.py", "generated", n=1))
        failures.append("examples/repose_client.py differs from the client generated from the "
                        "served document; regenerate it (README, Integrating):\n" + diff[:4000])
    else:
        print("examples/repose_client.py: equal to the client generated from /openapi.json")


def check_example(url, failures, d=None):
    target, mu_s, mu_r = 38.5, 0.6, 0.25
    extra = ["--diameter", str(d)] if d is not None else []
    out = subprocess.run([sys.executable, str(EXAMPLES / "plant_optimiser.py"), "--url", url,
                          "--target-aor", str(target), "--mu-s", str(mu_s), "--mu-r", str(mu_r)]
                         + extra, check=True, capture_output=True, text=True).stdout
    print(out, end="")
    d = 0.14 if d is None else d
    if f"drum {d} m" not in out:
        failures.append(f"the example did not answer for the {d} m drum")
    found = re.search(r"rpm (\d+\.\d+) \(Fr", out)
    if not found:
        failures.append("the example printed no rpm")
        return
    rpm = float(found.group(1))
    if abs(rpm - rpm_for(target, mu_s, mu_r, d)) > 1e-4:
        failures.append(f"rpm {rpm}, eq. 3 gives {rpm_for(target, mu_s, mu_r, d)} (D {d} m)")
    if abs(eq3(mu_s, mu_r, rpm, d) - target) > 1e-4:
        failures.append(f"eq. 3 at rpm {rpm} is {eq3(mu_s, mu_r, rpm, d)}, not {target}")
    rows = re.findall(r"mu_s (\S+) mu_r (\S+) rpm (\S+): AoR (\S+) deg", out)
    if len(rows) != 27:
        failures.append(f"{len(rows)} candidates printed, expected 27")
    for s, r, speed, aor in rows:
        want = eq3(float(s), float(r), float(speed), d)
        if abs(float(aor) - want) > 2e-6:
            failures.append(f"mu_s {s} mu_r {r} rpm {speed}: AoR {aor}, eq. 3 gives {want:.6f}")
    # At another drum than the model's 0.14 m, the example says the prediction is a Froude
    # scale-up, naming the model drum's speed with the same Fr: rpm sqrt(D / 0.14).
    best = re.search(r"closest to \S+ deg: mu_s \S+ mu_r \S+ rpm (\S+),", out)
    scale = re.search(r"scale-up: Froude similarity, as (\S+) rpm in the model's 0.14 m drum", out)
    if d != 0.14 and not (best and scale and
                          abs(float(scale.group(1)) - float(best.group(1)) * math.sqrt(d / 0.14))
                          < 1e-3):
        failures.append(f"the {d} m example does not say it scales the 0.14 m drum by Fr")
    if d == 0.14 and "scale-up:" in out:
        failures.append("the model's own drum printed a scale-up")
    print(f"plant example ({d} m drum): rpm and {len(rows)} AoRs agree with eq. 3")


def check_unreachable(failures):
    """A refused connection is the client's own ServiceUnreachable (an ApiError) naming the URL,
    and the plant example says so in one line and exits 1."""
    sys.path.insert(0, str(EXAMPLES))
    from repose_client import ApiError, Client, ServiceUnreachable  # noqa: E402
    with socket.socket() as s:  # a port nothing listens on once closed
        s.bind(("127.0.0.1", 0))
        url = f"http://127.0.0.1:{s.getsockname()[1]}"
    try:
        Client(url, timeout=5).get_health()
        failures.append(f"{url}: no error from a closed port")
    except ServiceUnreachable as e:
        if not isinstance(e, ApiError) or url not in str(e) or e.code != "unreachable":
            failures.append(f"unreachable: {e!r} (code {e.code})")
    except Exception as e:  # noqa: BLE001 -- what escaped is the failure
        failures.append(f"a refused connection escaped as {type(e).__name__}: {e}")
    run = subprocess.run([sys.executable, str(EXAMPLES / "plant_optimiser.py"), "--url", url],
                         capture_output=True, text=True)
    lines = run.stderr.strip().splitlines()
    if run.returncode != 1 or len(lines) != 1 or not lines[0].startswith(
            f"plant_optimiser: cannot reach the Repose service at {url}"):
        failures.append(f"plant example against {url}: exit {run.returncode}, "
                        f"stderr {run.stderr[-1000:]!r}")
    print(f"unreachable {url}: ServiceUnreachable; the example printed: {lines[:1]}")


def check_errors(url, failures):
    sys.path.insert(0, str(EXAMPLES))
    from repose_client import ApiError, Client  # noqa: E402
    client = Client(url)
    try:
        client.get_predict(11.0, 0.35, 20)
        failures.append("mu_s 11 was not refused")
    except ApiError as e:
        if (e.status, e.code, e.field) != (422, "out_of_range", "mu_s"):
            failures.append(f"mu_s 11: {e.status} {e.code} {e.field}")
    if not client.get_results(format="csv").startswith("source,preset,rpm,"):
        failures.append("GET /v1/results?format=csv did not answer CSV text")
    # A path parameter that is a name, not an id: stored, read back and deleted by name.
    client.post_measurements("rpm,mu_s,mu_r,aor_deg\n5,0.8,0.35,37.3\n", name="plant-1",
                             content_type="text/csv")
    if client.get_measurement("plant-1")["columns"]["rpm"] != [5]:
        failures.append("GET /v1/measurements/plant-1 did not read rpm 5 back")
    client.delete_measurement("plant-1")
    try:
        client.get_measurement("plant-1")
        failures.append("plant-1 was not deleted")
    except ApiError as e:
        if e.status != 404:
            failures.append(f"deleted plant-1: {e.status} {e.code}")
    print("client errors: ApiError carries status, code and field")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    failures = []
    with tempfile.TemporaryDirectory(prefix="repose-client-") as tmp:
        proc, url = start_server(sys.argv[1], Path(tmp))
        try:
            check_generated(url, failures)
            check_example(url, failures)
            check_example(url, failures, d=0.5)
            check_errors(url, failures)
        finally:
            proc.terminate()
            proc.wait(timeout=30)
    check_unreachable(failures)
    for f in failures:
        print("FAIL " + f)
    print(f"client check: {len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
