"""The generator of the hostile requests (hostile_requests.py): a seeded mix of the request
families (requests_http.py, requests_json.py, and here CSV bodies and in-range predictions);
request i is the same for the same seed."""
import json
import math
import random

from judging import Case
from raw_http import http_request
from requests_http import HttpRequests
from requests_json import JsonRequests
from vocabulary import BAD_CELLS, BAD_UTF8_BYTES, ODD_HEADERS, PRESETS, RESULT_OUT, UNKNOWN_NAMES


class Generator(HttpRequests, JsonRequests):
    """Hostile requests from a seeded random source; request i is the same for the same seed."""

    def __init__(self, seed):
        self.rng = random.Random(seed)
        self.kinds = [(20, self.target), (15, self.query), (22, self.json), (12, self.csv),
                      (6, self.bad_id), (5, self.method), (12, self.malformed), (4, self.non_http),
                      (4, self.predict)]

    def case(self, i):
        weights, makers = zip(*self.kinds)
        c = self.rng.choices(makers, weights)[0]()
        c.label = f"gen #{i}: {c.label}"
        return c

    # helpers

    def pick(self, seq):
        return self.rng.choice(seq)

    def odd_headers(self):
        return [self.pick(ODD_HEADERS)] if self.rng.random() < 0.15 else []

    def insert(self, text, piece, lo=1):
        at = self.rng.randint(lo, len(text))
        return text[:at] + piece + text[at:]

    def route_path(self, pattern):
        return pattern.replace("{id}", self.pick(["1", "2", "123"]))

    def unrouted(self):
        """A target no route matches."""
        return self.pick(["/v1/nosuch", "/v1/health/x", "/v1/jobs/1/x", "/v1/predictx", "/x",
                          "/v2/health", "/v1/jobs/abc/series"]) + f"-{self.rng.randrange(10**6)}"

    def uniform(self, lo, hi, log=False):
        v = math.exp(self.rng.uniform(math.log(lo), math.log(hi))) if log else \
            self.rng.uniform(lo, hi)
        return float(f"{min(max(v, lo), hi):.6g}")

    def csv(self):
        """A CSV for the results import or a measured dataset, with at least one poison."""
        r = self.uniform
        importing = self.rng.random() < 0.6
        speed = "froude" if self.rng.random() < 0.2 else "rpm"
        cols = [speed, "mu_s", "mu_r", "aor_deg"]
        cols += [c for c in ("aor_sd_deg", "drum_diameter_m", "humidity_pct")
                 if self.rng.random() < 0.4]
        self.rng.shuffle(cols)
        gen = {"rpm": lambda: r(1, 60), "froude": lambda: r(0.01, 0.5), "mu_s": lambda: r(0, 2),
               "mu_r": lambda: r(0, 1), "aor_deg": lambda: r(10, 60),
               "aor_sd_deg": lambda: r(0.1, 3), "drum_diameter_m": lambda: r(0.05, 1),
               "humidity_pct": lambda: r(20, 80)}
        rows = [[str(gen[c]()).encode() for c in cols] for _ in range(self.rng.randint(2, 4))]
        header = [c.encode() for c in cols]
        required = [speed, "mu_s", "mu_r", "aor_deg"]
        hows = ["bad_cell", "bad_cell", "missing_column", "header_only", "empty", "ragged",
                "open_quote", "duplicate_column", "empty_column_name", "bad_header_bytes",
                "mixed_column", "garbage", "bad_query"]
        if importing:
            hows.append("out_of_range")
        how = self.pick(hows)
        col = cols.index(self.pick(required))
        row = self.rng.randrange(len(rows))
        data = None
        if how == "bad_cell":
            rows[row][col] = self.pick(BAD_CELLS)
        elif how == "out_of_range":
            name = self.pick([c for c in cols if c in RESULT_OUT])
            rows[row][cols.index(name)] = self.pick(RESULT_OUT[name])
        elif how == "missing_column":
            del header[col]
            for rw in rows:
                del rw[col]
        elif how == "header_only":
            rows = []
        elif how == "empty":
            data = self.pick([b"", b"\n", b"\r\n\r\n", b" , \n"])
        elif how == "ragged":
            if self.rng.random() < 0.5:
                rows[row].append(b"1")
            else:
                rows[row].pop()
        elif how == "open_quote":
            rows[row][col] = b'"' + rows[row][col]
        elif how == "duplicate_column":
            header.append(header[col])
            for rw in rows:
                rw.append(rw[col])
        elif how == "empty_column_name":
            header.insert(0, b"")
            for rw in rows:
                rw.insert(0, b"1")
        elif how == "bad_header_bytes":
            header[col] = self.pick(BAD_UTF8_BYTES) + header[col]
        elif how == "mixed_column":
            header.append(b"lot")
            for i, rw in enumerate(rows):
                rw.append(b"7" if i == 0 else b"abc")
        elif how == "garbage":
            data = self.rng.randbytes(self.rng.randint(1, 2000))
        if data is None:
            eol = self.pick([b"\n", b"\r\n"])
            data = eol.join(b",".join(line) for line in [header] + rows) + eol
        if importing:
            query = {"preset": self.pick(PRESETS), "source": "hostile"}
            bad = {"preset": ["", "big", "TINY", "%FF"],
                   "source": ["", "a" * 65, "%FF", "%C0%AE", "%ED%A0%80"]}
            route = "/v1/results/import"
        else:
            query = {"name": f"hostile-{self.rng.randrange(10**9)}"}
            bad = {"name": ["", "%FF", "%C3", "%F4%90%80%80"]}
            route = "/v1/measurements"
        if how == "bad_query":
            pick = self.rng.random()
            if pick < 0.3:  # the required parameter missing
                query.pop("preset" if importing else "name")
            elif pick < 0.6:
                query[self.pick(UNKNOWN_NAMES)] = "1"
            else:
                name = self.pick(list(bad))
                query[name] = self.pick(bad[name])
        target = route + ("?" + "&".join(f"{k}={v}" for k, v in query.items()) if query else "")
        ctype = self.pick(["text/csv", "text/csv", "text/csv; charset=utf-8"])
        return Case(f"csv/{how}", f"POST {target[:100]} (CSV, {how})",
                    http_request("POST", target, data, ctype, self.odd_headers()))

    # in-range predictions: 200 with a physical AoR, or a 4xx

    def predict(self):
        def point():
            p = {"mu_s": self.uniform(0, 2), "mu_r": self.uniform(0, 2),
                 "rpm": self.uniform(0.1, 200, log=True)}
            if self.rng.random() < 0.5:
                p["drum_diameter_m"] = self.uniform(0.01, 10, log=True)
            return p
        preset = self.pick(PRESETS)
        if self.rng.random() < 0.7:
            target = "/v1/predict?" + "&".join(f"{k}={v}" for k, v in point().items()) + \
                f"&preset={preset}"
            return Case("predict", f"GET {target}", http_request("GET", target), "predict")
        body = json.dumps({"preset": preset,
                           "points": [point() for _ in range(self.rng.randint(1, 20))]})
        return Case("predict", f"POST /v1/predict ({body[:80]}...)",
                    http_request("POST", "/v1/predict", body, "application/json"), "predict")
