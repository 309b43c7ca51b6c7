"""The requests issue 12 names (D1, D2, D3, D5, D6), issue 30's cross-site writes (X1), its big
imports (B1), the rest of its probe (P2) and its wide diagnoses (W1), for the hostile-request
test (hostile_requests.py)."""
import random

from judging import Case
from raw_http import http_request

RESULTS_CSV = b"rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n10,0.5,0.2,30.5,0.4\n20,0.8,0.35,36.0,0.3\n"
MEASUREMENTS_CSV = (b"rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n5,0.8,0.35,37.25,0.33\n"
                    b"10,0.8,0.35,37.94,1.4\n20,0.8,0.35,40.28,0.67\n")


def issue_cases():
    """Every request issue 12 names, as a Case each."""
    deep = "[" * 200000 + "]" * 200000
    grid = '"grid":{"mu_s":[0.5],"mu_r":[0.1],"rpm":[10]}'
    poisoned = b"rpm,mu_s,mu_r,aor_deg,aor_sd_deg\n" + b"".join(
        b"1e-300,%s,0.1,30,1e-300\n" % mu for mu in (b"0.2", b"0.4", b"0.6", b"0.8"))

    def get(group, target, **kw):
        return Case(group, f"GET {target}", http_request("GET", target), **kw)

    def post(group, target, body, what, ctype="application/json", **kw):
        return Case(group, f"POST {target}, {what}", http_request("POST", target, body, ctype),
                    **kw)

    return [
        get("D1", "/%FF"),
        get("D1", "/v1/jobs/%FF"),
        Case("D1", "DELETE /v1/jobs/%FF", http_request("DELETE", "/v1/jobs/%FF")),
        get("D1", "/v1/sweeps/%FF"),
        get("D1", "/%c0%ae%c0%ae/etc/passwd"),
        get("D1", "/v1/predict?mu_s=0.5&mu_r=0.1&rpm=20&%C3=1"),
        get("D1", "/v1/diagnosis?dataset=%FF"),
        post("D1", "/v1/results/import?preset=quick", b"\xff" + RESULTS_CSV,
             "a CSV whose first byte is 0xFF", "text/csv"),
        post("D1", "/v1/measurements?name=d1", b"\xff" + MEASUREMENTS_CSV,
             "a CSV whose first byte is 0xFF", "text/csv"),
        post("D2", "/v1/sweeps", '{"preset":"tiny","base":{"x":' + deep + "}," + grid + "}",
             "base.x nested 200,000 deep (400 KB)"),
        post("D2", "/v1/jobs", '{"preset":"tiny","x":' + deep + "}", "x nested 200,000 deep"),
        post("D2", "/v1/predict", '{"points":' + deep + "}", "points nested 200,000 deep"),
        post("D2", "/v1/calibrate", '{"measurements":' + deep + "}",
             "measurements nested 200,000 deep"),
        post("D2", "/v1/measurements", '{"name":"d2","rows":' + deep + "}",
             "rows nested 200,000 deep"),
        post("D3", "/v1/results/import?preset=quick&source=%FF", RESULTS_CSV, "a valid CSV",
             "text/csv"),
        post("D3", "/v1/measurements?name=%FF", MEASUREMENTS_CSV, "a valid CSV", "text/csv"),
        get("D5", "/v1/predict?mu_s=0&mu_r=0&rpm=200&drum_diameter_m=10", expect="predict"),
        post("D6", "/v1/sweeps",
             '{"preset":"tiny","grid":{"mu_s":[0.5],"mu_r":[0.1],"rpm":[1e-400]}}',
             "grid rpm [1e-400]"),
        post("D6", "/v1/jobs", '{"preset":"tiny","mu_s":0.5,"mu_r":0.1,"rpm":1e-400}',
             "rpm 1e-400"),
        post("D6", "/v1/sweeps", '{"preset":"tiny","design":"sobol","n":1.5,"seed":1}',
             "sobol n 1.5"),
        post("D6", "/v1/sweeps", '{"preset":"tiny","design":"sobol","n":2,"seed":1.5}',
             "sobol seed 1.5"),
        post("D6", "/v1/jobs",
             '{"preset":"paper","duration_s":600,"mode":"fixed","sample_interval_s":0.01}',
             "a paper job of 600 s sampled every 0.01 s", status=422),
        post("D6", "/v1/results/import?preset=quick", poisoned,
             "four rows of rpm 1e-300 and aor_sd_deg 1e-300", "text/csv"),
    ]


def cross_site_cases():
    """Issue 30, item 1: writes a web page could send to the tokenless server on loopback, each
    refused with 403 before it stores anything: from another site's Origin (a text/plain or
    form post needs no CORS preflight), and through DNS rebinding (a Host naming the page's own
    domain, resolved to 127.0.0.1)."""
    evil = ("Origin: http://evil.example",)

    def write(what, method, target, body=b"", ctype=None, headers=evil, host="127.0.0.1"):
        return Case("X1", f"{method} {target}, {what}",
                    http_request(method, target, body, ctype, headers, host), status=403)

    return [
        write("a text/plain CSV from another site", "POST",
              "/v1/results/import?preset=paper&source=x", RESULTS_CSV, "text/plain"),
        write("a form post of a job from another site", "POST", "/v1/jobs",
              b"preset=tiny", "application/x-www-form-urlencoded"),
        write("a multipart measurement from another site", "POST", "/v1/measurements?name=x1",
              MEASUREMENTS_CSV, "multipart/form-data; boundary=x"),
        write("a job cancelled from another site", "DELETE", "/v1/jobs/1"),
        write("an opaque origin", "POST", "/v1/jobs", LEGIT_JOB_X1, "text/plain",
              ("Origin: null",)),
        write("a JSON job through DNS rebinding", "POST", "/v1/jobs", LEGIT_JOB_X1,
              "application/json", ("Origin: http://evil.example:8080",), "evil.example:8080"),
        write("a JSON job naming another Host, no Origin", "POST", "/v1/jobs", LEGIT_JOB_X1,
              "application/json", (), "evil.example"),
    ]


# The most rows one import stores (api/result_routes.hpp, kMaxImportRows).
MAX_IMPORT_ROWS = 100000


def short_rows(n):
    """A results CSV of n rows of 9 bytes each: 100 000 of them are 900 KB, as in issue 30."""
    return b"rpm,mu_s,mu_r,aor_deg\n" + b"".join(
        b"%d,%d,1,3%d\n" % (1 + i % 9, i % 7, i % 10) for i in range(n))


def big_import_cases():
    """Issue 30, item 2: imports at the row limit that must each be refused whole, before
    anything is stored (the valid largest import is sent at the end of the test, under load).
    Parsing 100 000 rows at background priority can take seconds on a loaded machine: 60 s."""
    def post(what, body, status):
        return Case("B1", f"POST /v1/results/import?preset=quick, {what}",
                    http_request("POST", "/v1/results/import?preset=quick&source=b1", body,
                                 "text/csv"), status=status, timeout_s=60)

    return [
        post(f"{MAX_IMPORT_ROWS + 1} rows (one over the limit)", short_rows(MAX_IMPORT_ROWS + 1),
             422),
        post(f"{MAX_IMPORT_ROWS} rows, the last out of range",
             short_rows(MAX_IMPORT_ROWS - 1) + b"5,3,1,95\n", 400),
    ]


LEGIT_JOB_X1 = b'{"preset":"tiny","mu_s":0.31,"mu_r":0.1,"rpm":20}'


METHOD_NAMES_P2 = 200  # distinct 10 KB method names; each once was a /metrics label kept forever


def probe_two_cases():
    """Issue 30, items 4 and 10: distinct long method names (answered 4xx, counted under one
    label: hostile_requests.py checks the size of /metrics after them), an HTTP/1.1 request with
    no Host or two, and a name with a NUL in it."""
    cases = [Case("P2", f"a 10 KB method name, #{i}",
                  http_request(b"X" * 10000 + b"%d" % i, "/v1/health"))
             for i in range(METHOD_NAMES_P2)]
    no_host = b"GET /v1/health HTTP/1.1\r\nConnection: close\r\n\r\n"
    two_hosts = (b"GET /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nHost: evil.example\r\n"
                 b"Connection: close\r\n\r\n")
    return cases + [
        Case("P2", "HTTP/1.1 without Host", no_host, status=400),
        Case("P2", "HTTP/1.1 with two Host lines", two_hosts, status=400),
        Case("P2", "GET /v1/measurements/hum%00x", http_request("GET", "/v1/measurements/hum%00x"),
             status=404),
    ]


def diagnosis_csv(rows, covariates, seed=30):
    """A measured dataset: AoR rising with rpm and the first three of `covariates` uniform
    covariate columns, plus noise of sd 0.3 deg."""
    r = random.Random(seed)
    head = ["rpm", "mu_s", "mu_r", "aor_deg", "aor_sd_deg"] + [f"c{i}" for i in range(covariates)]
    lines = [",".join(head)]
    for i in range(rows):
        rpm = 5 + 25 * i / max(1, rows - 1)
        c = [r.uniform(0, 1) for _ in range(covariates)]
        aor = 36 + 0.1 * rpm + r.gauss(0, 0.3) + sum(k * x for k, x in zip((4, 3, 2), c))
        lines.append(",".join([f"{rpm:.3f}", "0.8", "0.35", f"{aor:.3f}", "0.3"] +
                              [f"{x:.4f}" for x in c]))
    return ("\n".join(lines) + "\n").encode()


# Issue 30, item 3: the datasets the wide-diagnosis checks name, stored before them (legitimate
# posts): beyond the cost limit (40 rows with 80 covariates: 11,099 candidate tests, 8 s and 7 MB
# before the limit), within it but seconds of work (200 rows with 20), and milliseconds of work.
WIDE_DATASETS = {"w1-wide": (40, 80), "w1-medium": (200, 20), "w1-cheap": (10, 1)}


def wide_diagnosis_cases():
    """Issue 30, item 3: diagnoses beyond the cost limit, refused with 422 too_costly within a
    second by both routes that diagnose."""
    return [
        Case("W1", "GET /v1/diagnosis of 40 rows with 80 covariates",
             http_request("GET", "/v1/diagnosis?dataset=w1-wide"), status=422, code="too_costly",
             max_s=1.0),
        Case("W1", "POST /v1/model/extend of 40 rows with 80 covariates",
             http_request("POST", "/v1/model/extend", b'{"dataset":"w1-wide"}',
                          "application/json"), status=422, code="too_costly", max_s=1.0),
    ]
