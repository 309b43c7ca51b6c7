"""What an answer must be, for the hostile-request test (hostile_requests.py): a Case is one
request and what it must get; judge() lists the violations of the answer it got."""
from __future__ import annotations

import dataclasses

from raw_http import clip, strict_json


@dataclasses.dataclass
class Case:
    group: str  # what kind of request, e.g. "D1" or "json/truncate"
    label: str  # one line saying what it is
    data: bytes
    expect: str = "error"  # error | error_or_close | predict
    status: int | None = None  # an exact status the answer must have
    timeout_s: float | None = None  # the answer's time limit when longer than --timeout-s
    code: str | None = None  # the error code it must carry
    max_s: float | None = None  # the seconds within which it must come


def error_body_problem(answer):
    """Why the body is not {"error":{"code":str,"message":str,"field":str|null}}, or None."""
    ctype = answer.header("content-type")
    if not ctype.startswith("application/json"):
        return f"Content-Type {ctype!r}, not application/json"
    try:
        doc = strict_json(answer.body)
    except ValueError as e:
        return f"the body is not JSON ({e})"
    err = doc.get("error") if isinstance(doc, dict) else None
    if not isinstance(err, dict):
        return "the body has no error object"
    if not isinstance(err.get("code"), str) or not err["code"]:
        return "error.code is not a non-empty string"
    if not isinstance(err.get("message"), str):
        return "error.message is not a string"
    if "field" not in err or not isinstance(err["field"], (str, type(None))):
        return "error.field is not a string or null"
    return None


def prediction_problem(answer):
    """Why a 200 from a predict route is not a physical prediction, or None."""
    try:
        doc = strict_json(answer.body)
    except ValueError as e:
        return f"the body is not JSON ({e})"
    points = doc.get("predictions", [doc]) if isinstance(doc, dict) else None
    if not isinstance(points, list):
        return "no predictions"
    for i, p in enumerate(points):
        if isinstance(p, dict) and "error" in p and "predictions" in doc:
            # A batch answers a point it cannot predict with that point's error.
            err = p["error"]
            if not (isinstance(err, dict) and isinstance(err.get("code"), str)
                    and isinstance(err.get("message"), str)
                    and str(err.get("field", "")).startswith(f"points[{i}].")):
                return f"prediction {i}: {p!r} is neither a prediction nor that point's error"
            continue
        aor = p.get("aor_deg") if isinstance(p, dict) else None
        if not isinstance(aor, (int, float)) or not 0 < aor < 90:
            return f"prediction {i}: aor_deg {aor!r} is not in (0, 90)"
        for key in ("ci95_deg", "pi95_deg"):
            pair = p.get(key)
            if not (isinstance(pair, list) and len(pair) == 2
                    and all(isinstance(v, (int, float)) for v in pair)):
                return f"prediction {i}: {key} {pair!r} is not two numbers"
    return None


def judge(case, answer):
    """The (kind, detail) violations of one answer, given what the request must get."""
    if answer.outcome in ("closed", "reset"):
        if case.expect == "error_or_close":
            return []
        return [("no answer", f"connection {answer.outcome} without a response")]
    if answer.outcome != "answered":
        return [(answer.outcome, answer.summary())]
    found = []
    if "x-injected" in answer.headers:
        found.append(("header injection", "the response carries the injected X-Injected header"))
    status = answer.status
    if status >= 500:
        found.append(("5xx", answer.summary()))
    elif case.expect == "predict" and status == 200:
        problem = prediction_problem(answer)
        if problem:
            found.append(("unphysical prediction", f"{problem}: {clip(answer.body, 300)}"))
    elif status < 400:
        found.append(("accepted", f"{answer.summary()} (the request is invalid)"))
    elif case.status and status != case.status:
        found.append(("wrong status", f"{status}, not {case.status}: {clip(answer.body, 300)}"))
    if status >= 400:
        problem = error_body_problem(answer)
        if problem:
            found.append(("bad error body", f"{problem}: {clip(answer.body, 300)}"))
        elif case.code and strict_json(answer.body)["error"]["code"] != case.code:
            found.append(("wrong code", f"not {case.code}: {clip(answer.body, 300)}"))
    if case.max_s is not None and answer.seconds > case.max_s:
        found.append(("slow", f"answered in {answer.seconds:.2f} s, more than {case.max_s} s"))
    return found
