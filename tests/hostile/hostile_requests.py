#!/usr/bin/env python3
"""Hostile-request test of the real `repose serve` binary (issue 12, item 3).

    hostile_requests.py BINARY [--seed S] [--count N] [--budget-s T] [--show K] ...

Starts `BINARY serve` on 127.0.0.1 (a free port, a fresh SQLite file in a temporary folder, one
worker with one thread), queues one legitimate tiny job, then sends

  1. every request issue 12 names (D1, D2, D3, D5, D6), issue 30's cross-site writes (X1),
     each refused with 403, its big imports (B1: over the row limit 422, a bad last row 400),
     the rest of its probe (P2: long method names, then /metrics must stay under 64 KB;
     HTTP/1.1 without Host; a NUL in a name) and its wide diagnoses (W1), each refused with 422
     too_costly within a second, and
  2. a seeded, reproducible set of generated hostile requests: mutated targets, garbage query
     parameters, JSON and CSV bodies that are each invalid by construction, malformed HTTP,
     non-HTTP bytes, and in-range predictions,

and checks that

  - the daemon never dies (after a crash it is restarted on the same database, so one run lists
    every failure; the generated phase stops after --max-crashes crashes);
  - a well-formed HTTP request gets a 4xx whose body is {"error":{"code","message","field"}}
    (in-range predictions: 200 with every aor_deg in (0, 90), or such a 4xx); never 2xx or 5xx;
  - malformed HTTP and non-HTTP bytes get such a 4xx or a closed connection;
  - GET /v1/health answers 200 within --health-limit-s every --health-every requests;
  - nothing a refused request carried is stored, and /v1/results, /v1/measurements and
    /v1/model/versions answer 200 with JSON;
  - at the end, a valid import of the largest size (100 000 rows) is stored whole while
    GET /v1/health, asked every 50 ms meanwhile, answers within --health-limit-s each time;
  - diagnoses whose clients hang up free the compute threads: a cheap diagnosis asked right
    after four such clients left answers within --hang-up-limit-s (W1);
  - the legitimate job ends `done`, and SIGTERM, sent while six diagnoses of seconds each are
    asked, stops the daemon with exit code 0 within the documented 10 s (W1).

Every request is raw bytes on its own connection (`Connection: close`; nothing re-encodes the
target). The client half-closes after sending, so a server waiting for more bytes sees the end.
Exit status: 0 clean, 1 violations (the first --show printed with their exact bytes), 2 when the
test itself could not run.

The parts, beside this file: raw_http.py (the HTTP exchange over a raw socket), judging.py (what
an answer must be), issue_requests.py (the requests issue 12 names), vocabulary.py (the bad values),
generator.py with requests_http.py and requests_json.py (the generated requests, by family) and
server_process.py (the `repose serve` process); this file holds the test and its report.
"""
from __future__ import annotations

import argparse
import collections
import dataclasses
import os
import socket
import sys
import tempfile
import threading
import time

from generator import Generator
from issue_requests import (MAX_IMPORT_ROWS, WIDE_DATASETS, big_import_cases, cross_site_cases,
                            diagnosis_csv, issue_cases, probe_two_cases, short_rows,
                            wide_diagnosis_cases)
from judging import Case, judge
from raw_http import clip, exchange, http_request, strict_json
from server_process import Server, SetupError, exit_text

LEGIT_JOB = b'{"preset":"tiny","mu_s":0.5,"mu_r":0.1,"rpm":20}'


@dataclasses.dataclass
class Violation:
    kind: str
    case: Case
    detail: str
    answer: str = ""


class HostileTest:
    def __init__(self, args, server):
        self.args, self.server = args, server
        self.violations = []
        self.statuses = collections.Counter()
        self.history = collections.deque(maxlen=6)  # (case, answer) of the newest requests
        self.sent = self.generated = self.crashes = self.health_checks = 0
        self.slowest_health = 0.0
        self.slowest = (0.0, "")
        self.legit_id, self.legit_posted = None, 0.0
        self.strays = False  # some POST was accepted: cancel the jobs it may have queued
        self.phase_times = {}
        self.issue_answers = []  # (case, answer or None)

    def violation(self, kind, case, detail, answer=None):
        self.violations.append(Violation(kind, case, detail, answer.summary() if answer else ""))

    # sending, with crash detection

    def exchange(self, case):
        """Sends one case; after a crash records it and restarts the server, and sends the case
        once more if it never reached the server. Returns the answer, or None when the server
        died of it."""
        for _ in range(2):
            answer = exchange(self.server.port, case.data,
                              max(self.args.timeout_s, case.timeout_s or 0))
            self.history.append((case, answer))
            # A crash shows as a connection closed without an answer, or refused when it came
            # after an answer: give the process a moment to end then.
            grace = 1.0 if answer.outcome == "refused" or (
                answer.outcome != "answered" and case.expect != "error_or_close") else 0.0
            if not self.server.dead(grace):
                return answer
            self.record_crash()
            self.server.start()
            self.history.clear()
            if answer.outcome != "refused":
                return None
        return None

    def record_crash(self):
        """A crash violation, blamed on the newest request that reached the server."""
        self.crashes += 1
        sent = [(c, a) for c, a in self.history if a.outcome != "refused"] or list(self.history)
        case = sent[-1][0]
        recent = "\n".join(f"      {c.label[:60]}: {clip(c.data, 100)} -> {a.summary()[:60]}"
                           for c, a in self.history)
        ended = exit_text(self.server.proc.returncode)
        self.violation("crash", case, f"the server ended with {ended} during or after this request"
                       f" (start {self.server.starts}); log tail:\n{indent(self.server.tail())}\n"
                       f"    the last requests sent:\n{recent}")

    def send(self, case):
        """Sends one case and judges its answer; returns the answer (None: the server died)."""
        answer = self.exchange(case)
        self.sent += 1
        if answer is None:
            self.statuses["crash"] += 1
            return None
        self.statuses[str(answer.status or answer.outcome)] += 1
        if answer.seconds > self.slowest[0]:
            self.slowest = (answer.seconds, case.label)
        for kind, detail in judge(case, answer):
            self.violation(kind, case, detail, answer)
        if answer.status and answer.status < 300 and case.data.startswith(b"POST"):
            self.strays = True
        return answer

    def fetch_json(self, target, what):
        """(case, answer, the JSON object of a 200 answer or None)."""
        case = Case("check", f"GET {target} ({what})", http_request("GET", target))
        answer = self.exchange(case)
        try:
            doc = strict_json(answer.body) if answer and answer.status == 200 else None
        except ValueError:
            doc = None
        return case, answer, doc if isinstance(doc, dict) else None

    def get_json(self, target, what):
        """The JSON object GET target answers with 200; else None, and a violation."""
        case, answer, doc = self.fetch_json(target, what)
        if doc is None and answer is not None:
            self.violation("listing", case, f"GET {target} does not answer 200 with a JSON object",
                           answer)
        return doc

    # checks

    def check_metrics(self):
        """After the probe's long method names, /metrics stays small (it grew 10 KB a name)."""
        case = Case("check", "GET /metrics", http_request("GET", "/metrics"))
        answer = self.exchange(case)
        if answer is None:
            return
        if answer.status != 200 or len(answer.body) > 64 * 1024:
            self.violation("metrics", case, f"status {answer.status}, {len(answer.body)} bytes "
                           "after the long method names (at most 64 KB)", answer)

    def check_health(self):
        case = Case("health", "GET /v1/health", http_request("GET", "/v1/health"))
        answer = self.exchange(case)
        self.health_checks += 1
        if answer is None:
            return
        self.slowest_health = max(self.slowest_health, answer.seconds)
        try:
            ok = answer.status == 200 and strict_json(answer.body).get("status") == "ok"
        except ValueError:
            ok = False
        if not ok or answer.seconds > self.args.health_limit_s:
            self.violation("health", case, f"after {self.sent} requests: not 200 "
                           f"{{'status':'ok'}} within {self.args.health_limit_s} s", answer)
        if self.strays:
            self.cancel_strays()

    def check_store(self, when):
        """The listings answer, and nothing a refused request carried was stored."""
        results = self.get_json("/v1/results?limit=100000", when)
        if results is not None:
            imported = [r for r in results.get("results", []) if isinstance(r, dict)
                        and not str(r.get("source", "")).startswith("engine")]
            if imported:
                self.violation("stored", Case("check", f"GET /v1/results ({when})", b""),
                               f"{len(imported)} imported result(s) stored although every import "
                               f"sent was invalid; sources: "
                               f"{sorted({repr(r.get('source')) for r in imported})[:5]}")
        datasets = self.get_json("/v1/measurements", when)
        names = [d.get("name") for d in (datasets or {}).get("datasets", [])
                 if d.get("name") not in WIDE_DATASETS]
        if names:
            self.violation("stored", Case("check", f"GET /v1/measurements ({when})", b""),
                           f"{len(names)} dataset(s) stored although every one sent was invalid: "
                           f"{names[:5]!r}")
        self.get_json("/v1/model/versions", when)

    def cancel_strays(self):
        """Cancels the jobs that accepted invalid requests queued, so they do not load the run."""
        self.strays = False
        for status in ("queued", "running"):
            doc = self.get_json(f"/v1/jobs?status={status}&limit=1000", "stray jobs") or {}
            for job in doc.get("jobs", []):
                if job.get("id") != self.legit_id:
                    exchange(self.server.port, http_request("DELETE", f"/v1/jobs/{job['id']}"),
                             self.args.timeout_s)

    def big_import_under_probes(self):
        """The largest valid import, stored whole, while health keeps answering in time."""
        started = time.monotonic()
        case = Case("B1", f"POST /v1/results/import, {MAX_IMPORT_ROWS} valid rows",
                    http_request("POST", "/v1/results/import?preset=quick&source=b1",
                                 short_rows(MAX_IMPORT_ROWS), "text/csv"))
        answer = []
        importer = threading.Thread(
            target=lambda: answer.append(exchange(self.server.port, case.data, 60)))
        importer.start()
        health = Case("B1", "GET /v1/health during the import", http_request("GET", "/v1/health"))
        slowest = 0.0
        while importer.is_alive():
            probe = exchange(self.server.port, health.data, self.args.timeout_s)
            slowest = max(slowest, probe.seconds)
            if probe.status != 200 or probe.seconds > self.args.health_limit_s:
                self.violation("big import", health, f"not 200 within {self.args.health_limit_s}"
                               f" s while {MAX_IMPORT_ROWS} rows were imported", probe)
                break
            time.sleep(0.05)
        importer.join()
        self.phase_times["big import"] = time.monotonic() - started
        self.slowest_health = max(self.slowest_health, slowest)
        try:
            imported = strict_json(answer[0].body).get("imported")
        except ValueError:
            imported = None
        if answer[0].status != 200 or imported != MAX_IMPORT_ROWS:
            self.violation("big import", case, f"not 200 with imported {MAX_IMPORT_ROWS}",
                           answer[0])
        total = (self.get_json("/v1/results?preset=quick&limit=1", "after the big import")
                 or {}).get("total")
        if total != MAX_IMPORT_ROWS:
            self.violation("big import", case, f"{total} quick results stored, not "
                           f"{MAX_IMPORT_ROWS}")

    def post_legit_job(self):
        answer = exchange(self.server.port, http_request("POST", "/v1/jobs", LEGIT_JOB,
                                                         "application/json"), self.args.timeout_s)
        try:
            self.legit_id = strict_json(answer.body)["id"]
        except (ValueError, KeyError, TypeError):
            raise SetupError(f"POST /v1/jobs {LEGIT_JOB!r}: {answer.summary()}") from None
        self.legit_posted = time.monotonic()

    def wait_legit_job(self):
        case = Case("job", f"the legitimate job {self.legit_id}", LEGIT_JOB)
        deadline = self.legit_posted + self.args.job_timeout_s
        job = {}
        while time.monotonic() < deadline:
            job = self.fetch_json(f"/v1/jobs/{self.legit_id}", "the legitimate job")[2] or job
            if job.get("status") in ("done", "failed", "cancelled"):
                break
            time.sleep(1)
        self.phase_times["legit job"] = time.monotonic() - self.legit_posted
        if job.get("status") != "done":
            self.violation("legit job", case, f"status {job.get('status')!r} after "
                           f"{self.phase_times['legit job']:.0f} s (attempts "
                           f"{job.get('attempts')}, error {job.get('error')!r})")

    # wide diagnoses (issue 30, item 3)

    def store_wide_datasets(self):
        for name, (rows, covariates) in WIDE_DATASETS.items():
            answer = exchange(self.server.port, http_request(
                "POST", f"/v1/measurements?name={name}", diagnosis_csv(rows, covariates),
                "text/csv"), self.args.timeout_s)
            if answer.status != 201:
                raise SetupError(f"storing dataset {name}: {answer.summary()}")

    def ask_diagnosis(self, name):
        """A connection with a GET /v1/diagnosis of the named dataset sent, nothing read."""
        sock = socket.create_connection(("127.0.0.1", self.server.port), self.args.timeout_s)
        sock.sendall(http_request("GET", f"/v1/diagnosis?dataset={name}"))
        return sock

    def check_hang_up(self):
        """Four clients ask for seconds of diagnosis and hang up; a cheap one must then answer
        within --hang-up-limit-s, not wait behind their work."""
        socks = [self.ask_diagnosis("w1-medium") for _ in range(4)]
        time.sleep(0.3)
        for sock in socks:
            sock.close()
        case = Case("W1", "GET /v1/diagnosis of 10 rows after 4 clients of 200-row diagnoses "
                    "hung up", http_request("GET", "/v1/diagnosis?dataset=w1-cheap"))
        answer = self.exchange(case)
        self.issue_answers.append((case, answer))
        if answer is not None and (answer.status != 200 or
                                   answer.seconds > self.args.hang_up_limit_s):
            self.violation("hang-up", case, f"not 200 within {self.args.hang_up_limit_s} s "
                           f"({answer.seconds:.2f} s)", answer)

    def stop_with_diagnoses_asked(self):
        """SIGTERM while six clients wait for seconds of diagnosis each: exit 0 within 10 s."""
        socks = [self.ask_diagnosis("w1-medium") for _ in range(6)]
        time.sleep(0.5)
        started = time.monotonic()
        code = self.server.stop()
        took = time.monotonic() - started
        for sock in socks:
            sock.close()
        self.phase_times["SIGTERM with 6 diagnoses asked"] = took
        case = Case("W1", "SIGTERM with 6 diagnoses of 200 rows asked", b"")
        if code is not None and took > 10.0:
            self.violation("slow stop", case, f"exit {took:.1f} s after SIGTERM, more than the "
                           f"documented 10 s")
        return code

    # the run

    def run(self):
        started = time.monotonic()
        self.post_legit_job()
        self.store_wide_datasets()
        self.issue_answers = [(case, self.send(case))
                              for case in issue_cases() + cross_site_cases() + big_import_cases()
                              + probe_two_cases() + wide_diagnosis_cases()]
        self.check_metrics()
        self.check_hang_up()
        self.check_health()
        self.check_store("after the issue's requests")
        self.cancel_strays()
        self.phase_times["issue's requests"] = time.monotonic() - started

        started = time.monotonic()
        gen = Generator(self.args.seed)
        for i in range(self.args.count):
            if time.monotonic() - started > self.args.budget_s:
                print(f"hostile_requests: time budget of {self.args.budget_s} s spent after "
                      f"{i} generated requests", file=sys.stderr)
                break
            if self.crashes >= self.args.max_crashes:
                print(f"hostile_requests: {self.crashes} crashes; the generated phase stops "
                      f"after {i} requests", file=sys.stderr)
                break
            self.send(gen.case(i))
            self.generated += 1
            if self.generated % self.args.health_every == 0:
                self.check_health()
        self.check_health()
        self.phase_times["generated requests"] = time.monotonic() - started
        if self.generated < self.args.count:
            self.violation("incomplete", Case("run", "the generated phase", b""),
                           f"only {self.generated} of {self.args.count} generated requests sent")

        self.check_store("at the end")
        self.cancel_strays()
        self.big_import_under_probes()
        self.wait_legit_job()
        code = self.stop_with_diagnoses_asked()
        if code != 0:
            self.violation("exit code", Case("run", "SIGTERM at the end", b""),
                           f"repose serve ended with {exit_text(code)}, not exit code 0; log "
                           f"tail:\n{indent(self.server.tail())}")

    def report(self, wall):
        print(f"hostile_requests: seed {self.args.seed}, {self.sent} requests "
              f"({self.generated} generated) in {wall:.1f} s; server started "
              f"{self.server.starts} time(s), {self.crashes} crash(es)")
        print("  phases: " + ", ".join(f"{k} {v:.1f} s" for k, v in self.phase_times.items()))
        print("  answers: " + ", ".join(f"{k}: {v}" for k, v in sorted(self.statuses.items())))
        print(f"  health: {self.health_checks} checks, slowest {self.slowest_health * 1e3:.1f} ms;"
              f" slowest request {self.slowest[0] * 1e3:.1f} ms ({self.slowest[1][:80]})")
        print("  the issues' requests:")
        repeated = collections.Counter()  # numbered cases ("..., #N") print once, with a count
        for case, answer in self.issue_answers:
            stem, numbered, _ = case.label.partition(", #")
            repeated[stem] += 1
            if not numbered or repeated[stem] == 1:
                print(f"    {case.group} {case.label[:76]:76} -> {short(answer)}")
        for stem, n in repeated.items():
            if n > 1:
                print(f"    ({n} cases '{stem}, #N' in all; the first is shown)")
        if not self.violations:
            print("hostile_requests: no violations")
            return
        groups = collections.OrderedDict()
        for v in self.violations:
            groups.setdefault((v.kind, v.case.group), []).append(v)
        print(f"hostile_requests: {len(self.violations)} violation(s), by kind and request group:")
        for (kind, group), vs in groups.items():
            print(f"  {kind:22} {group:28} {len(vs):5}  e.g. {vs[0].case.label[:90]}")
        if self.args.show:
            print(f"the first {min(self.args.show, len(self.violations))}:")
        for n, v in enumerate(self.violations[:self.args.show], 1):
            print(f"{n:3}. [{v.kind}] {v.case.label}")
            if v.case.data:
                print(f"     request: {clip(v.case.data, 600)}")
            print(f"     {v.detail}")
            if v.answer and v.answer not in v.detail:
                print(f"     answer: {v.answer}")


def short(answer):
    """Status and error code of an answer, in a few words."""
    if answer is None:
        return "the server died"
    if answer.outcome != "answered":
        return answer.outcome
    if answer.status < 400:
        return f"{answer.status} ({len(answer.body)} B)"
    try:
        return f"{answer.status} {strict_json(answer.body)['error']['code']}"
    except (ValueError, KeyError, TypeError):
        return f"{answer.status} {clip(answer.body, 40)}"


def indent(text, prefix="      | "):
    return "\n".join(prefix + line for line in text.splitlines())


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("binary", help="the repose executable")
    p.add_argument("--seed", type=int, default=12, help="seed of the generated requests")
    p.add_argument("--count", type=int, default=20000, help="generated requests to send")
    p.add_argument("--budget-s", type=float, default=150, help="time limit of the generated phase")
    p.add_argument("--timeout-s", type=float, default=5, help="per-request answer timeout")
    p.add_argument("--health-every", type=int, default=200, help="requests between health checks")
    p.add_argument("--health-limit-s", type=float, default=1.0, help="health answer time limit")
    p.add_argument("--hang-up-limit-s", type=float, default=2.0,
                   help="time limit of a cheap diagnosis asked after four clients hung up")
    p.add_argument("--job-timeout-s", type=float, default=240,
                   help="time the legitimate job has to finish, from its POST")
    p.add_argument("--max-crashes", type=int, default=25,
                   help="crashes after which the generated phase stops")
    p.add_argument("--show", type=int, default=20, help="violations printed in full")
    args = p.parse_args()
    started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="repose-hostile-") as folder:
        server = Server(os.path.abspath(args.binary), folder)
        test = HostileTest(args, server)
        try:
            server.start()
            test.run()
        except SetupError as e:
            print(f"hostile_requests: cannot go on: {e}", file=sys.stderr)
            if not test.violations:
                return 2
        finally:
            server.kill()
        test.report(time.monotonic() - started)
    return 1 if test.violations else 0


if __name__ == "__main__":
    sys.exit(main())
