#!/usr/bin/env python3
"""Writes a Python client for the Repose HTTP API from its OpenAPI document: one method per
operationId (snake_case), path parameters first, then the required query parameters, the body,
and the optional parameters as keywords, each documented from its schema (type, range, allowed
values, default). The generated module uses only the standard library.

Usage:
  python3 examples/generate_client.py --url http://127.0.0.1:8080 > examples/repose_client.py
  python3 examples/generate_client.py --file openapi.json -o examples/repose_client.py
"""
import argparse
import json
import re
import sys
import urllib.request

TYPES = {"number": "float", "integer": "int", "string": "str", "boolean": "bool",
         "object": "dict", "array": "list"}

HEADER = '''"""Client for the Repose HTTP API {version}, generated from its OpenAPI document by
examples/generate_client.py: do not edit. Regenerate against a running server with
    python3 examples/generate_client.py --url http://127.0.0.1:8080 > examples/repose_client.py
Each method returns the decoded JSON answer (text for CSV, HTML and metrics answers) and raises
ApiError for an error answer (ServiceUnreachable, a kind of ApiError, when the service does not
answer at all). Standard library only; one Client may be shared by threads.
"""
import json
import urllib.error
import urllib.parse
import urllib.request

DEFAULT_URL = {default_url!r}


class ApiError(Exception):
    """An error answer of the service: HTTP status, code, message and the field at fault."""

    def __init__(self, status, code, message, field=None):
        super().__init__(f"{{status}} {{code}}: {{message}}")
        self.status, self.code, self.message, self.field = status, code, message, field


class ServiceUnreachable(ApiError):
    """No answer from the service at all: connection refused, host unknown, timed out or dropped.
    status is None, code "unreachable", and url the request's."""

    def __init__(self, base_url, method, path, reason):
        reason = getattr(reason, "strerror", None) or str(reason)
        message = (f"cannot reach the Repose service at {{base_url}} ({{method}} {{path}}): "
                   f"{{reason}}")
        Exception.__init__(self, message)
        self.status, self.code, self.message, self.field = None, "unreachable", message, None
        self.url = base_url + path


class Client:
    """The service at `base_url`; `token` is sent as a bearer token on every request (a server
    started with --token-file needs it on POST and DELETE)."""

    def __init__(self, base_url=DEFAULT_URL, token=None, timeout=60.0):
        self.base_url = base_url.rstrip("/")
        self.token = token
        self.timeout = timeout

    def _call(self, method, path, query=None, body=None, content_type=None, accept=None,
              headers=None):
        pairs = []
        for name, value in (query or {{}}).items():
            if value is None:
                continue
            pairs.append((name, ("true" if value else "false") if isinstance(value, bool)
                          else str(value)))
        url = self.base_url + path + ("?" + urllib.parse.urlencode(pairs) if pairs else "")
        data = None
        headers = dict({{"Accept": accept or "application/json"}},
                       **{{k: v for k, v in (headers or {{}}).items() if v is not None}})
        if body is not None:
            content_type = content_type or "application/json"
            data = (json.dumps(body) if content_type == "application/json" else body).encode()
            headers["Content-Type"] = content_type
        if self.token:
            headers["Authorization"] = "Bearer " + self.token
        request = urllib.request.Request(url, data=data, method=method, headers=headers)
        try:
            with urllib.request.urlopen(request, timeout=self.timeout) as answer:
                text = answer.read().decode()
                kind = answer.headers.get("Content-Type", "")
        except urllib.error.HTTPError as e:
            text = e.read().decode()
            try:
                error = json.loads(text)["error"]
            except (ValueError, KeyError, TypeError):
                raise ApiError(e.code, "http_error", text or e.reason) from None
            raise ApiError(e.code, error.get("code"), error.get("message"),
                           error.get("field")) from None
        except (urllib.error.URLError, OSError) as e:  # HTTPError, an answer, is caught above
            raise ServiceUnreachable(self.base_url, method, path,
                                     getattr(e, "reason", e)) from None
        return json.loads(text) if kind.startswith("application/json") else text
'''


def snake(name):
    return re.sub(r"(?<=[a-z0-9])([A-Z])", r"_\1", name).lower()


def number_text(value):
    return str(int(value)) if isinstance(value, float) and value.is_integer() else repr(value)


def resolve(doc, schema):
    while "$ref" in schema:
        schema = doc["components"]["schemas"][schema["$ref"].rsplit("/", 1)[1]]
    return schema


def describe(schema):
    """What a value must be, in words: type, allowed values, range, default."""
    if "anyOf" in schema:
        kinds = [describe(s) for s in schema["anyOf"]]
        text = " or ".join(k for k in kinds if k)
    elif "const" in schema:
        text = json.dumps(schema["const"])
    else:
        kind = schema.get("type", "any")
        kinds = kind if isinstance(kind, list) else [kind]
        text = " or ".join(TYPES.get(k, "None" if k == "null" else k) for k in kinds)
        if schema.get("type") == "array" and "type" in schema.get("items", {}):
            text = f"list[{describe({'type': schema['items']['type']})}]"
        if schema.get("type") == "object" and "additionalProperties" in schema and isinstance(
                schema["additionalProperties"], dict):
            text = f"dict[str, {describe(schema['additionalProperties'])}]"
        if "enum" in schema:
            text += ", one of " + ", ".join(json.dumps(v) for v in schema["enum"])
        low = schema.get("minimum", schema.get("exclusiveMinimum"))
        left = "(" if "exclusiveMinimum" in schema else "["
        if low is not None and "maximum" in schema:
            text += f" in {left}{number_text(low)}, {number_text(schema['maximum'])}]"
        elif low is not None:
            text += f" {'>' if left == '(' else '>='} {number_text(low)}"
        elif "maximum" in schema:
            text += f" <= {number_text(schema['maximum'])}"
        if "pattern" in schema:
            text += f" matching {schema['pattern']}"
        if "maxItems" in schema:
            text += f", at most {schema['maxItems']} items"
    if "default" in schema:
        text += f", default {json.dumps(schema['default'])}"
    return text


def wrap(text, indent, width=91, hang="    "):
    """Lines of at most `width` (a docstring's lines are indented 8 more), continuations indented
    by `hang` more than the first."""
    words, lines, line, lead = text.split(), [], "", indent
    for word in words:
        if line and len(lead) + len(line) + 1 + len(word) > width:
            lines.append(lead + line)
            line, lead = word, indent + hang
        else:
            line = f"{line} {word}" if line else word
    if line:
        lines.append(lead + line)
    return lines


def body_lines(doc, content, indent):
    """The body argument's documentation: its media types and, for JSON, its fields."""
    lines = []
    for media, item in content.items():
        schema = resolve(doc, item["schema"])
        if media != "application/json":
            lines += wrap(f"{media} (str): {schema.get('description', '')}", indent)
            continue
        lines += wrap(f"{media} (dict): " + schema.get("description", "a JSON object"), indent)
        required = set(schema.get("required", []))
        for name, field in schema.get("properties", {}).items():
            text = describe(resolve(doc, field))
            note = field.get("description") or resolve(doc, field).get("description", "")
            mark = ", required" if name in required else ""
            lines += wrap(f"{name} ({text}{mark}){': ' + note if note else ''}", indent + "    ")
    return lines


def method_source(doc, path, verb, op):
    params = op.get("parameters", [])
    path_params = [p for p in params if p["in"] == "path"]
    required = [p for p in params if p["in"] == "query" and p["required"]]
    optional = [p for p in params if p["in"] == "query" and not p["required"]]
    header_params = [dict(p, name=snake(p["name"].replace("-", "")), header=p["name"])
                     for p in params if p["in"] == "header"]
    maps = [p for p in optional if p.get("explode") and p["schema"].get("type") == "object"]
    optional = [p for p in optional if p not in maps]
    body = op.get("requestBody", {}).get("content", {})
    ok = next(r for s, r in op["responses"].items() if s.startswith("2"))
    produces = list(ok.get("content", {}))

    args = ["self"] + [p["name"] for p in path_params] + [p["name"] for p in required]
    if body:
        args.append("body")
    keywords = [f"{p['name']}=None" for p in optional + header_params]
    keywords += [f"{p['name']}=None" for p in maps]
    if len(body) > 1:
        keywords.append(f"content_type={list(body)[0]!r}")
    if len(produces) > 1:
        keywords.append(f"accept={produces[0]!r}")
    signature = args + (["*"] + keywords if keywords else [])

    doc_lines = wrap(op["summary"].rstrip(".") + ".", "", width=88, hang="")
    if op.get("description"):
        doc_lines += [""] + wrap(op["description"], "", hang="")
    doc_lines += ["", f"{verb.upper()} {path}"]
    arg_lines = []
    for p in path_params + required + optional + header_params + maps:
        mark = ", required" if p.get("required") else ""
        text = f"{p['name']} ({describe(p['schema'])}{mark}): {p.get('description', '')}"
        arg_lines += wrap(text, "    ")
    if body:
        arg_lines += ["    body: the request body, as"] + body_lines(doc, body, "        ")
    if len(body) > 1:
        arg_lines += wrap("content_type: the body's media type, one of " + ", ".join(body), "    ")
    if len(produces) > 1:
        arg_lines += wrap("accept: the answer's media type, one of " + ", ".join(produces), "    ")
    if arg_lines:
        doc_lines += ["", "Args:"] + arg_lines
    returns = []
    for media, item in ok.get("content", {}).items():
        schema = item["schema"]
        name = schema["$ref"].rsplit("/", 1)[1] if "$ref" in schema else None
        keys = list(resolve(doc, schema).get("properties", {}))
        if media == "application/json":
            returns.append(f"{name or 'JSON'} (dict)" + (": " + ", ".join(keys) if keys else ""))
        else:
            returns.append(f"{media} text (str)")
    doc_lines += ["", "Returns:"] + wrap("; ".join(returns), "    ")
    errors = [s for s in op["responses"] if s[0] in "45"]
    raises = ", ".join(errors) + ", or any other error status" if errors else "any error status"
    doc_lines += ["", "Raises:"] + wrap("ApiError: " + raises, "    ")

    target = path
    for p in path_params:
        # An integer id as an int; a name percent-encoded, so that "a/b" stays one segment.
        value = (f"int({p['name']})" if p["schema"].get("type") == "integer"
                 else f"urllib.parse.quote(str({p['name']}), safe='')")
        target = target.replace("{" + p["name"] + "}", "{" + value + "}")
    call = [f'"{verb.upper()}"', f'f"{target}"' if path_params else f'"{path}"']
    query = [f'"{p["name"]}": {p["name"]}' for p in required + optional]
    query += [f"**({p['name']} or {{}})" for p in maps]
    if body:
        call.append("body=body")
        call.append("content_type=content_type" if len(body) > 1
                    else f"content_type={list(body)[0]!r}")
    if len(produces) > 1:
        call.append("accept=accept")
    if header_params:
        call.append("headers={" + ", ".join(f'"{p["header"]}": {p["name"]}'
                                            for p in header_params) + "}")

    out = wrap_list(f"    def {snake(op['operationId'])}(", signature, "):")
    out.append('        """' + doc_lines[0])
    out += [("        " + line) if line else "" for line in doc_lines[1:]]
    out.append('        """')
    if query:
        one = "        query = {" + ", ".join(query) + "}"
        out += [one] if len(one) <= 99 else (
            ["        query = {"] + [f"            {q}," for q in query] + ["        }"])
        call.insert(2, "query=query")
    out += wrap_list("        return self._call(", call, ")")
    return out


def wrap_list(start, items, end, width=99):
    """start + items joined by ", " + end, continued under the first item when too long."""
    lines, line = [], start
    for i, item in enumerate(items):
        piece = item + (", " if i + 1 < len(items) else end)
        if len(line) + len(piece.rstrip()) > width and line != start:
            lines.append(line.rstrip())
            line = " " * len(start) + piece
        else:
            line += piece
    if not items:
        line += end
    lines.append(line.rstrip())
    return lines


def generate(doc):
    out = HEADER.format(version=doc["info"]["version"], default_url=doc["servers"][0]["url"])
    methods = []
    for path, ops in doc["paths"].items():
        for verb, op in ops.items():
            methods.append("\n".join(method_source(doc, path, verb, op)))
    return out + "\n" + "\n\n".join(methods) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--url", help="a running server, e.g. http://127.0.0.1:8080")
    source.add_argument("--file", help="a saved /openapi.json")
    parser.add_argument("-o", "--output", help="write here instead of standard output")
    args = parser.parse_args()
    if args.url:
        with urllib.request.urlopen(args.url.rstrip("/") + "/openapi.json", timeout=30) as answer:
            doc = json.load(answer)
    else:
        with open(args.file) as f:
            doc = json.load(f)
    text = generate(doc)
    if args.output:
        with open(args.output, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
