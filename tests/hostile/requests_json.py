"""The JSON-body family of the generated hostile requests (hostile_requests.py): a plausible
body per JSON route, broken by one to three poisons (semantic ones in the document, a textual one
in its text), each enough for the service to refuse it."""
import dataclasses
import json
import re

from judging import Case
from raw_http import http_request
from vocabulary import (BAD_NUMBER_LITERALS, BAD_UTF8_BYTES, BASE_FIELDS, BOOL_BAD, ELEMENT_BAD,
                        GRID_BAD, MEASUREMENT_FIELDS, NUMBER_BAD, PRESETS,
                        SPEC_FIELDS, STRING_BAD, UNKNOWN_KEYS)


class Raw(str):
    """JSON text placed into a document as it is."""


def dump(value):
    """JSON text of a document that may hold Raw parts."""
    if isinstance(value, Raw):
        return str(value)
    if isinstance(value, dict):
        return "{" + ",".join(f"{key_text(k)}:{dump(v)}" for k, v in value.items()) + "}"
    if isinstance(value, list):
        return "[" + ",".join(dump(v) for v in value) + "]"
    return json.dumps(value)


def key_text(key):
    """A Raw key is JSON string content as it is (escapes included)."""
    return f'"{key}"' if isinstance(key, Raw) else json.dumps(key)


@dataclasses.dataclass
class Body:
    """A plausible JSON body and the parts of it that poisons may break."""
    doc: dict
    objects: list  # (object, {field: bad values}): objects that refuse unknown keys
    arrays: list  # (array, bad elements)


class JsonRequests:
    """POST bodies for the JSON routes; a mixin of Generator (uses its rng and helpers)."""

    def json_body(self, route):
        r, u = self.uniform, self.rng.random
        if route == "/v1/jobs":
            doc = {"preset": self.pick(PRESETS), "mu_s": r(0, 1), "mu_r": r(0, 0.5),
                   "rpm": r(1, 60)}
            if u() < 0.3:
                doc["force"] = u() < 0.5
            return Body(doc, [(doc, {**SPEC_FIELDS, "force": BOOL_BAD})], [])
        if route == "/v1/sweeps":
            base = {"mu_s": r(0, 1)} if u() < 0.5 else {}
            if u() < 0.5:
                grid = {"mu_s": [r(0, 1)], "mu_r": [r(0, 0.5)], "rpm": [r(1, 60)]}
                doc = {"preset": "tiny", "base": base, "grid": grid}
                arrays = [(grid["mu_s"], GRID_BAD + ["-1", "11", "1e9"]),
                          (grid["mu_r"], GRID_BAD + ["-1", "11"]),
                          (grid["rpm"], GRID_BAD + ["0", "-1", "1e-400", "1e9"])]
                objects = [(doc, {"base": ELEMENT_BAD, "grid": ELEMENT_BAD + ["{}"]}),
                           (grid, {k: ["[]", "5", '"x"', "{}"] for k in grid})]
            else:
                box = {"rpm_lo": r(1, 10), "rpm_hi": r(20, 60)}
                doc = {"preset": "tiny", "base": base, "design": self.pick(["sobol", "lhs"]),
                       "n": 2, "seed": self.rng.randrange(100), "box": box}
                arrays = []
                objects = [(doc, {"n": ["1.5", "0", "-1", "2001", "1e9", '"2"', "2.0",
                                        "99999999999999999999", "-9223372036854775809"],
                                  "seed": ["1.5", "-1", "1e30", '"1"', "99999999999999999999"],
                                  "design": ['"nope"', "5", '""', '"SOBOL"'],
                                  "box": ["5", "[]", '{"rpm_lo":50,"rpm_hi":10}']}),
                           (box, {"rpm_lo": NUMBER_BAD + ["0"], "rpm_hi": NUMBER_BAD + ["201"]})]
            return Body(doc, objects + [(base, BASE_FIELDS)], arrays)
        if route == "/v1/predict":
            points = [{"mu_s": r(0, 2), "mu_r": r(0, 2), "rpm": r(0.1, 200)}
                      for _ in range(self.rng.randint(1, 5))]
            doc = {"preset": self.pick(PRESETS), "points": points}
            # A point's bad value fails that point alone (200 with its error in its place), so
            # only its shape poisons the request: an unknown key (no fields to break).
            return Body(doc, [(doc, {"preset": STRING_BAD, "points": ["5", '"x"', "{}", "true"]}),
                              (self.pick(points), {})], [(points, ELEMENT_BAD)])
        if route == "/v1/calibrate":
            ms = [{"rpm": r(1, 60), "aor_deg": r(20, 50), "aor_sd_deg": r(0.1, 2)}
                  for _ in range(self.rng.randint(1, 5))]
            doc = {"measurements": ms, "prior_mu_s": r(0.1, 1)}
            return Body(doc, [(doc, {"preset": STRING_BAD, "measurements": ["5", "[]", "{}"],
                                     "prior_mu_s": NUMBER_BAD + ["0", "2"],
                                     "drum_diameter_m": NUMBER_BAD + ["0", "11"]}),
                              (self.pick(ms), MEASUREMENT_FIELDS)], [(ms, ELEMENT_BAD)])
        if route == "/v1/model/extend":
            doc = {"dataset": "nosuch", "baseline": "refit"}
            return Body(doc, [(doc, {"dataset": ["5", "[]", "{}"], "baseline": STRING_BAD,
                                     "alpha": NUMBER_BAD + ["0.6"]})], [])
        rows = [{"rpm": r(1, 60), "mu_s": 0.8, "mu_r": 0.35, "aor_deg": r(20, 50)}
                for _ in range(self.rng.randint(1, 4))]
        doc = {"name": f"hostile-{self.rng.randrange(10**9)}", "rows": rows}
        return Body(doc, [(doc, {"name": ["5", '""', "[]", "{}", "true"],
                                 "rows": ["5", "[]", '"x"', "{}", "[5]", "[[1]]"],
                                 "mu_s": NUMBER_BAD, "drum_diameter_m": NUMBER_BAD + ["0"]})],
                    [(rows, ["5", '"x"', "[]", "null", '{"rpm":1}'])])

    def json(self):
        """A POST body for a JSON route, with one to three poisons, each enough to refuse it."""
        route = self.pick(["/v1/jobs", "/v1/sweeps", "/v1/predict", "/v1/calibrate",
                           "/v1/model/extend", "/v1/measurements"])
        body = self.json_body(route)
        semantic = {"unknown_key": 3, "bad_field": 5, "deep_value": 1, "not_object": 1, "huge": 0.3}
        textual = ["truncate", "bad_utf8", "control_char", "lone_surrogate", "bad_escape",
                   "trailing", "leading", "bad_number", "comment", "single_quotes",
                   "missing_comma", "trailing_comma", "empty"]
        if body.arrays:
            semantic["bad_element"] = 2
        # Each poison alone makes the body invalid. Several semantic ones may combine (the one
        # replacing the whole document last), textual ones not: two could repair each other.
        poisons = self.rng.choices(list(semantic), list(semantic.values()),
                                   k=self.rng.choice([0, 1, 1, 2]))
        poisons.sort(key=lambda p: p == "not_object")
        if not poisons or self.rng.random() < 0.3:
            poisons.append(self.pick(textual))
        for p in poisons:
            if p in semantic:
                self.poison_doc(body, route, p)
        text = dump(body.doc)
        if poisons[-1] in textual:
            text = self.poison_text(text, poisons[-1])
        data = text.encode("utf-8", "surrogateescape")
        ctype = self.pick(["application/json"] * 6 + [None, "text/plain", "application/x-www-form-"
                          "urlencoded", "application/json; charset=utf-8"])
        return Case(f"json/{poisons[0]}", f"POST {route} ({'+'.join(poisons)})",
                    http_request("POST", route, data, ctype, self.odd_headers()))

    def poison_doc(self, body, route, poison):
        obj, fields = self.pick(body.objects)
        if poison == "unknown_key":
            obj[Raw(self.pick(UNKNOWN_KEYS))] = Raw(self.pick(["1", '"x"', "null", "{}", "[]"]))
        elif poison == "bad_field" and not fields:
            obj[Raw(self.pick(UNKNOWN_KEYS))] = Raw(self.pick(["1", '"x"', "null", "{}", "[]"]))
        elif poison == "bad_field":
            name = self.pick(list(fields))
            obj[name] = Raw(self.pick(fields[name]))
        elif poison == "deep_value":
            depth = self.pick([33, 64, 257, 1000, 10000, 100000, 200000])
            deep = ("[" * depth + "]" * depth if self.rng.random() < 0.7
                    else '{"a":' * depth + "1" + "}" * depth)
            obj[self.pick(list(fields) + ["x"])] = Raw(deep)
        elif poison == "not_object":
            body.doc = Raw(self.pick(["[" + dump(body.doc) + "]", "1", '"x"', "null", "true",
                                      "[]", '"' + "{}" + '"']))
            body.objects, body.arrays = [({}, {"x": ["1"]})], []  # nothing left to poison
        elif poison == "huge" and route in ("/v1/predict", "/v1/calibrate"):
            key = "points" if route == "/v1/predict" else "measurements"
            one = ('{"mu_s":0.5,"mu_r":0.1,"rpm":20}' if key == "points"
                   else '{"rpm":20,"aor_deg":38}')
            body.doc[key] = Raw("[" + ",".join([one] * 10001) + "]")
        elif poison == "huge" and route == "/v1/sweeps" and "grid" in body.doc:
            body.doc["grid"] = {"mu_s": [0.1 + i / 100 for i in range(50)],
                                "mu_r": [i / 100 for i in range(41)], "rpm": [10]}
        elif poison == "huge":
            body.doc[Raw("x" * self.rng.choice([10**4, 10**5, 10**6]))] = 1
        elif poison == "bad_element" and body.arrays:
            array, bad = self.pick(body.arrays)
            array[self.rng.randrange(len(array))] = Raw(self.pick(bad))

    def poison_text(self, text, poison):
        quotes = [i for i, c in enumerate(text) if c == '"'] or [0]
        after_quote = self.pick(quotes) + 1
        if poison == "truncate":
            return text[:self.rng.randrange(len(text))]
        if poison == "bad_utf8":
            return text[:after_quote] + self.pick(BAD_UTF8_BYTES).decode(
                "utf-8", "surrogateescape") + text[after_quote:]
        if poison == "control_char":
            return text[:after_quote] + self.pick(["\x00", "\x01", "\x0b", "\x0c", "\x1f"]) + \
                text[after_quote:]
        if poison == "lone_surrogate":
            return text[:after_quote] + self.pick(["\\ud800", "\\udc00", "\\udbff x"]) + \
                text[after_quote:]
        if poison == "bad_escape":
            return text[:after_quote] + self.pick(["\\x41", "\\u12Z", "\\q", "\\u+041"]) + \
                text[after_quote:]
        if poison == "trailing":
            return text + self.pick([" x", "}", "{}", ",", "\x00", '\x00{"x":1}', "]", " 1",
                                     "\udcff"])
        if poison == "leading":
            return self.pick(["x", "\ufeff\ufeff", ")]}'", "\x00", ",", "\udcff"]) + text
        if poison == "bad_number":
            m = list(re.finditer(r"(?<=[:\[,])-?\d[\d.eE+-]*", text))
            if m:
                hit = self.pick(m)
                return text[:hit.start()] + self.pick(BAD_NUMBER_LITERALS) + text[hit.end():]
            return text + " NaN"
        if poison == "comment":  # after the first character, so never inside a string
            return text[:1] + self.pick(["/*x*/", "//x\n", "#x\n"]) + text[1:]
        if poison == "single_quotes":
            return text.replace('"', "'") if '"' in text else "'" + text + "'"
        if poison == "missing_comma":
            return text.replace(",", " ", 1) if "," in text else text.replace(":", " ", 1) + "{"
        if poison == "trailing_comma":
            return text[:-1] + ",}" if text.endswith("}") else text + ","
        return self.pick(["", " ", "\r\n", "\t"])  # empty
