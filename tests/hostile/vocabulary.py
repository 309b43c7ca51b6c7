"""The vocabulary of the generated hostile requests (hostile_requests.py): the routes, and the bad
values each part of a request may get: path bytes, query names and values, ids, headers, methods,
JSON fields and literals, CSV cells."""

# Every route and the methods it answers.
ROUTES = {
    "/": {"GET"}, "/openapi.json": {"GET"}, "/metrics": {"GET"}, "/v1/health": {"GET"},
    "/v1/jobs": {"GET", "POST"}, "/v1/jobs/{id}": {"GET", "DELETE"},
    "/v1/jobs/{id}/series": {"GET"}, "/v1/jobs/{id}/snapshot": {"GET"},
    "/v1/sweeps": {"GET", "POST"}, "/v1/sweeps/{id}": {"GET"}, "/v1/presets": {"GET"},
    "/v1/results": {"GET"}, "/v1/results/import": {"POST"}, "/v1/model": {"GET"},
    "/v1/model/versions": {"GET"}, "/v1/predict": {"GET", "POST"}, "/v1/predict/rpm": {"GET"},
    "/v1/calibrate": {"POST"}, "/v1/measurements": {"GET", "POST"}, "/v1/diagnosis": {"GET"},
    "/v1/model/extend": {"POST"},
}
# Decoded bytes that route paths are made of; a path holding any other byte matches no route.
ROUTE_BYTES = set(b"abcdefghijklmnopqrstuvwxyz0123456789-._/")
PRESETS = ["paper", "quick", "tiny"]

# Percent-escaped bytes that are not UTF-8: overlong forms, surrogates, past U+10FFFF, truncated.
BAD_UTF8 = ["%FF", "%FE", "%C0%AE", "%C0%AF", "%C1%BF", "%E0%80%AE", "%F0%80%80%AF", "%ED%A0%80",
            "%ED%BF%BF", "%F4%90%80%80", "%F8%88%80%80%80", "%C3", "%E2%82", "%80", "%BF%BF"]
BAD_ESCAPES = ["%", "%G0", "%0G", "%zz", "%%", "%x", "%-1", "%+1", "%%41"]
ODD_UNICODE = ["%00", "%C3%A9", "%F0%9F%99%82", "%EF%BB%BF", "%E2%80%AE", "%0D%0A", "%7F",
               "%252e%252e%252f", "%5C", "%20"]
TRAVERSALS = ["/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/..%2f..%2fetc%2fpasswd",
              "/%c0%ae%c0%ae/etc/passwd", "/v1/..%5c..%5cwindows%5cwin.ini",
              "/static/../../../etc/shadow", "//etc/passwd", "/v1/jobs/../../../etc/passwd",
              "/%2e%2e%2f%2e%2e%2fetc%2fpasswd", "/....//....//etc/passwd"]
# Query values that are no number anywhere (from_chars and JSON alike).
NOT_NUMBERS = ["", "abc", "NaN", "nan", "inf", "-inf", "Infinity", "1e309", "-1e309", "0x10",
               "1.2.3", "1e", "--1", "%2B1", "%201", "1%00", "%FF", "%C3", "%D9%A1", "1,5", "5%205",
               "null", "true", "%E2%88%9E"]
NOT_INTEGERS = NOT_NUMBERS + ["1.5", "1e3", "99999999999999999999", "0.0"]
# The GET routes that refuse unknown query parameters: parameter -> values it refuses.
QUERY_ROUTES = {
    "/v1/jobs": {"status": ["", "QUEUED", "done%20", "x", "%FF", "running%00", "queued,done"],
                 "limit": NOT_INTEGERS + ["0", "-1", "100001"],
                 "offset": NOT_INTEGERS + ["-1", "9223372036854775807"]},
    "/v1/sweeps": {"limit": NOT_INTEGERS + ["0", "-1", "101"]},
    "/v1/results": {"preset": ["", "big", "TINY", "tiny%00", "%FF", "paper,quick", "tiny%20"],
                    "limit": NOT_INTEGERS + ["0", "-1", "100001"],
                    "offset": NOT_INTEGERS + ["-1", "9223372036854775807"],
                    "format": ["", "xml", "CSV", "json%00", "%FF"]},
    "/v1/model": {"preset": ["", "big", "TINY", "%FF", "paper%0D%0AX-Injected:%201"]},
    "/v1/model/versions": {"preset": ["", "big", "Quick", "%C3", "tiny%20"]},
    "/v1/predict": {"mu_s": NOT_NUMBERS + ["-1", "11", "1e9"],
                    "mu_r": NOT_NUMBERS + ["-1", "11", "1e9"],
                    "rpm": NOT_NUMBERS + ["0", "-5", "0.05", "201", "1e9", "1e-400"],
                    "drum_diameter_m": NOT_NUMBERS + ["0", "-1", "0.001", "11", "1e9"],
                    "preset": ["", "big", "PAPER", "%FF"]},
    "/v1/predict/rpm": {"mu_s": NOT_NUMBERS + ["-1", "11"], "mu_r": NOT_NUMBERS + ["-1", "11"],
                        "aor_deg": NOT_NUMBERS + ["-1", "91", "1e9"],
                        "drum_diameter_m": NOT_NUMBERS + ["0", "11"],
                        "preset": ["", "big", "%FF"],
                        "extrapolate": ["", "yes", "1", "TRUE", "%FF"]},
    "/v1/diagnosis": {"dataset": ["nosuch", "", "%FF", "%00", "a" * 300, "..%2f..%2fx"],
                      "baseline": ["", "nope", "%FF"], "preset": ["", "big", "%FF"],
                      "alpha": NOT_NUMBERS + ["0", "0.6", "-1", "1"]},
}
REQUIRED_QUERY = {"/v1/predict": ["mu_s", "mu_r", "rpm"],
                  "/v1/predict/rpm": ["mu_s", "mu_r", "aor_deg"], "/v1/diagnosis": ["dataset"]}
GOOD_QUERY = {"status": "queued", "limit": "10", "offset": "0", "preset": "paper", "format": "json",
              "mu_s": "0.5", "mu_r": "0.1", "rpm": "20", "drum_diameter_m": "0.14", "aor_deg": "38",
              "extrapolate": "true", "dataset": "nosuch", "baseline": "refit", "alpha": "0.05"}
UNKNOWN_NAMES = ["x", "Mu_s", "mu_s%20", "%20rpm", "rpm%00", "%FF", "%C3", "%C0%AE", "__proto__",
                 "a" * 500, "%E2%80%AE", "preset[]", "limit%5B0%5D", "%0D%0AX-Injected:%201", "="]
# Path ids that name no job or sweep (nothing here parses to a small positive integer).
BAD_IDS = ["0", "-1", "-0", "00", "1.0", "1e3", "0x1", "abc", "%201", "1%00", "%2B1", "1+1",
           "99999999999999999999", "9223372036854775808", "-9223372036854775809", "%FF", "1%FF",
           "%C3%A9", "%E2%80%AE1", "NaN", "%00", "1;2", "1,2", "%2e%2e", "%7Bid%7D", "%D9%A1",
           "1%0D%0AX-Injected:%201"]
# Header lines a well-formed request may carry; none makes a refused request valid.
ODD_HEADERS = [b"Accept: \xff\xfe", b"Accept: text/csv", b"Content-Type: text/csv\xff",
               b"Authorization: Bearer \xff\xc0\xae", b"User-Agent: \xc3", b"X-Forwarded-For: \xff",
               b"Accept: */*; q=NaN", b"Cookie: a=\xff", b"Accept-Encoding: gzip\x80"]
OTHER_METHODS = ["PUT", "PATCH", "OPTIONS", "TRACE", "PROPFIND", "FOO", "get", "Get", "GETS",
                 "POSTX", "M-SEARCH", "BREW", "LINK", "DELETE", "POST", "GET"]

# JSON fields the poisons below break, with values each refuses. Every number field of the
# service has a lower bound >= 0 and an upper bound < 1e15.
NUMBER_BAD = ['"abc"', '"0.5"', "[]", "[0.5]", "{}", "true", '""', "-1", "-0.001", "-1e6", "1e15",
              "1e309", "-1e309", "1" + "0" * 400, '{"$gt":0}']
STRING_BAD = ["5", "[]", "{}", "true", '"nope"', '""', '"TINY"', '"tiny "', '"tiny\\u0000"',
              '"\\u00ff"', '["tiny"]']
BOOL_BAD = ['"true"', "1", "0", "[]", '"yes"', "{}"]
SPEC_FIELDS = {
    "preset": STRING_BAD, "mu_s": NUMBER_BAD, "mu_r": NUMBER_BAD,
    "rpm": NUMBER_BAD + ["0", "0.05", "1e-400", "201"], "fill_fraction": NUMBER_BAD + ["0.9"],
    "duration_s": NUMBER_BAD + ["601"], "drum_diameter_m": NUMBER_BAD + ["0", "11"],
    "restitution": NUMBER_BAD + ["0", "1.5"], "sample_interval_s": NUMBER_BAD + ["0", "2"],
    "seed": ["1.5", "-1", "1e30", '"1"', "[]", "18446744073709551615", "99999999999999999999"],
    "max_particles": ["0", "-1", "1.5", "1e9", '"5"', "-9223372036854775809"],
    "mode": STRING_BAD, "modulus_convention": STRING_BAD, "periodic_axial": BOOL_BAD,
    # a friction may be infinite: 1e309 and 1e400 parse to +inf, which it takes
    "cylinder_mu_s": [v for v in NUMBER_BAD if v not in ("1e309", "1" + "0" * 400)]
    + ['"-inf"', '"Infinity"'],
    "gravity_m_s2": NUMBER_BAD,
}
# A sweep's base: its preset is replaced by the sweep's own, so it is no poison there.
BASE_FIELDS = {k: v for k, v in SPEC_FIELDS.items() if k != "preset"}
MEASUREMENT_FIELDS = {"rpm": NUMBER_BAD + ["0", "201"], "aor_deg": NUMBER_BAD + ["91"],
                      "aor_sd_deg": NUMBER_BAD + ["0", "46"]}
ELEMENT_BAD = ["5", '"x"', "[]", "null", "true", "[{}]"]  # where an object must be
GRID_BAD = ['"x"', '"0.5"', "[]", "null", "true", "[{}]"]  # where a number must be
UNKNOWN_KEYS = ["x", "unknown_field", "Preset", "mu_s ", " rpm", "rpm\\u0000", "__proto__",
                "constructor", "\\u00e9", "\\ud83d\\ude42", "a" * 300, "", "$where", "mu-s"]
# Text-level breakages of a JSON document: each leaves text no JSON parser accepts.
BAD_UTF8_BYTES = [b"\xff", b"\xfe", b"\xc0\xae", b"\xed\xa0\x80", b"\xc3", b"\x80",
                  b"\xf4\x90\x80\x80", b"\xe2\x82"]
BAD_NUMBER_LITERALS = ["NaN", "Infinity", "-Infinity", "nan", "01", "1.", ".5", "+1", "0x10", "1e",
                       "--1", "1_000", "1e+"]

# CSV cells no numeric column accepts, and per-column values outside the results import's ranges.
BAD_CELLS = [b"abc", b"nan", b"NaN", b"inf", b"-inf", b"Infinity", b"1e309", b"-1e309", b"",
             b"0x10", b"1.2.3", b"1e", b"--1", b"null", b"\xd9\xa1\xd9\xa2", b"1\x000", b"\xff",
             b"\xc0\xae", b"5 5", b"\xef\xbc\x95"]
RESULT_OUT = {"rpm": [b"0", b"-5", b"201", b"1e6"], "froude": [b"0", b"1", b"-0.1", b"2"],
              "mu_s": [b"-1", b"11"], "mu_r": [b"-1", b"11"],
              "aor_deg": [b"0", b"90", b"95", b"-1"], "aor_sd_deg": [b"0", b"-1", b"91"],
              "drum_diameter_m": [b"0", b"-1", b"11"]}
