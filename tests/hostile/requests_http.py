"""The HTTP-level families of the generated hostile requests (hostile_requests.py): unroutable
targets, refused query parameters, ids that name nothing, unanswered methods (all well-formed
HTTP, a 4xx each), and malformed HTTP and non-HTTP bytes (a 4xx or a closed connection)."""
from judging import Case
from raw_http import http_request
from vocabulary import (BAD_ESCAPES, BAD_IDS, BAD_UTF8, GOOD_QUERY, ODD_UNICODE, OTHER_METHODS,
                        QUERY_ROUTES, REQUIRED_QUERY, ROUTE_BYTES, ROUTES, TRAVERSALS,
                        UNKNOWN_NAMES)


class HttpRequests:
    """Requests broken in the request line, headers or framing; a mixin of Generator (uses its
    rng and helpers)."""

    # well-formed HTTP, refused by the service

    def target(self):
        """A route's path made unroutable or malformed; any method."""
        path = self.route_path(self.pick(list(ROUTES)))
        how = self.pick(["percent", "bad_utf8", "bad_escape", "odd_unicode", "traversal", "long",
                         "segments", "crlf"])
        if how == "percent":
            for _ in range(self.rng.randint(1, 4)):
                byte = self.pick([b for b in range(256) if b not in ROUTE_BYTES])
                path = self.insert(path, f"%{byte:02X}")
        elif how == "bad_utf8":
            path = self.insert(path, self.pick(BAD_UTF8))
        elif how == "bad_escape":
            path = self.insert(path, self.pick(BAD_ESCAPES))
        elif how == "odd_unicode":
            path = self.insert(path, self.pick(ODD_UNICODE))
        elif how == "traversal":
            path = self.pick(TRAVERSALS)
        elif how == "long":
            path += "/" + "a" * self.rng.choice([1000, 8000, 15000, 20000])
        elif how == "segments":
            path += "/a" * self.rng.choice([100, 2000, 7000])
        else:
            path = self.insert(path, "%0D%0AX-Injected:%201")
        method = self.pick(["GET", "GET", "GET", "DELETE", "POST"])
        return Case(f"target/{how}", f"{method} {path[:100]}",
                    http_request(method, path, "{}" if method == "POST" else b"",
                                 "application/json" if method == "POST" else None))

    def query(self):
        """A query-checking GET route with at least one parameter it refuses."""
        route = self.pick(list(QUERY_ROUTES))
        params = QUERY_ROUTES[route]
        query = {n: GOOD_QUERY[n] for n in REQUIRED_QUERY.get(route, [])}
        for name in params:
            if self.rng.random() < 0.4:
                query[name] = GOOD_QUERY[name]
        how = self.pick(["unknown", "bad_value", "bad_value", "missing", "duplicate"])
        if how == "missing" and route not in REQUIRED_QUERY:
            how = "bad_value"
        pairs = list(query.items())
        if how == "unknown":
            pairs.insert(self.rng.randint(0, len(pairs)), (self.pick(UNKNOWN_NAMES), "1"))
        elif how == "bad_value":
            name = self.pick(list(params))
            query[name] = self.pick(params[name])
            pairs = list(query.items())
        elif how == "missing":
            query.pop(self.pick(REQUIRED_QUERY[route]))
            pairs = list(query.items())
        else:  # twice, both refused: whichever one a server keeps
            name = self.pick(list(params))
            pairs = [(k, v) for k, v in pairs if k != name]
            pairs += [(name, self.pick(params[name])), (name, self.pick(params[name]))]
        target = route + "?" + "&".join(f"{k}={v}" for k, v in pairs)
        return Case(f"query/{how}", f"GET {target[:120]}",
                    http_request("GET", target, headers=self.odd_headers()))

    def bad_id(self):
        """A job or sweep path whose id names nothing."""
        pid = self.pick(BAD_IDS + [str(self.rng.randrange(10**12, 2**63))])
        method, pattern = self.pick([("GET", "/v1/jobs/{id}"), ("GET", "/v1/jobs/{id}/series"),
                                     ("GET", "/v1/jobs/{id}/snapshot"),
                                     ("DELETE", "/v1/jobs/{id}"), ("GET", "/v1/sweeps/{id}")])
        target = pattern.replace("{id}", pid)
        accept = self.pick([(), (), ("Accept: text/csv",)])
        return Case("id", f"{method} {target[:100]}", http_request(method, target,
                                                                    headers=accept))

    def method(self):
        """A method a route does not answer."""
        pattern = self.pick(list(ROUTES))
        method = self.pick([m for m in OTHER_METHODS if m not in ROUTES[pattern]])
        path = self.route_path(pattern)
        body = self.pick([b"", b"{}", b"x" * 100])
        return Case("method", f"{method} {path}", http_request(method, path, body))

    # malformed HTTP and non-HTTP bytes: a 4xx JSON answer or a closed connection

    def malformed(self):
        t = self.unrouted().encode()
        host = b"Host: 127.0.0.1\r\n"
        how = self.pick(["version", "request_line", "raw_target", "crlf", "header", "length",
                         "chunked", "truncated", "form"])
        if how == "version":
            v = self.pick([b"HTTP/1.x", b"HTTP/2", b"HTTP/", b"HTTPS/1.1", b"http/1.1",
                           b"HTTP/1.1.1", b"HTTP/01.1", b"HTTP/1.1 x", b"", b"HTTP/9.9",
                           b"HTTP/0.9", b"HTTP/1,1", b"HTTP/1.1\x00", b"HTTP/3.0", b"HTTP/1.10"])
            data = b"GET " + t + b" " + v + b"\r\n" + host + b"\r\n"
        elif how == "request_line":  # @ stands for the target
            data = self.pick([b"GET\r\n", b"GET  @ HTTP/1.1\r\n", b"GET\t@\tHTTP/1.1\r\n",
                              b" GET @ HTTP/1.1\r\n", b"GET @  HTTP/1.1\r\n", b"G(T @ HTTP/1.1\r\n",
                              b"GET @ HTTP/1.1 extra\r\n", b"\r\nGET @ HTTP/1.1\r\n",
                              b"GET @ HTTP/1.1\n", b"GET @\rHTTP/1.1\r\n", b"@ HTTP/1.1\r\n",
                              b"GET", b"GET @", b"\x00GET @ HTTP/1.1\r\n", b"GET\x00@ HTTP/1.1\r\n",
                              b"GET @ HTTP/1.1\r\r\n"]).replace(b"@", t) + host + b"\r\n"
        elif how == "raw_target":  # raw bytes inside a route's path (never '?', '#' or '%')
            path = self.route_path(self.pick([p for p in ROUTES if p != "/"])).encode()
            for _ in range(self.rng.randint(1, 3)):
                byte = self.pick([0, 1, 9, 11, 12, 13, 10, 32, 127, 34, 60, 92, 94, 96, 124,
                                  128, 192, 254, 255, self.rng.randrange(128, 256)])
                at = self.rng.randint(1, len(path) - 1)
                path = path[:at] + bytes([byte]) + path[at:]
            data = b"GET " + path + b" HTTP/1.1\r\n" + host + b"\r\n"
        elif how == "crlf":
            line = b"GET " + t + b" HTTP/1.1\r\n" + host
            data = self.pick([b"GET " + t + b"\r\nX-Injected: 1\r\n HTTP/1.1\r\n" + host + b"\r\n",
                              line + b"X-A: a\r\nX-Injected: 1\r\n\r\n",
                              line + b"X-A: a\nX-Injected: 1\r\n\r\n",
                              line + b"X-A: a\rX-Injected: 1\r\n\r\n"])
        elif how == "header":
            bad = self.pick([b"NoColon", b"Bad Header: x", b"Bad-Header : x", b": empty-name",
                             b"X(y): z", b"X-Nul: a\x00b", b"X-Ctl: a\x01b", b" folded: line",
                             b"\tfolded", b"X-Cr: a\rb", b"X-Long: " + b"a" * 20000,
                             b"\r\n".join(b"X-N%d: v" % i for i in range(2000)),
                             b"Host: other", b"Content-Type: \xff\xfe", b"X\xff: v",
                             b"Connection: close, \x00", b"Expect: 100-continue"])
            data = b"GET " + t + b" HTTP/1.1\r\n" + host + bad + b"\r\n\r\n"
        elif how == "length":
            cl = self.pick([b"Content-Length: 5\r\nContent-Length: 6", b"Content-Length: abc",
                            b"Content-Length: -1", b"Content-Length: +5", b"Content-Length: 5 5",
                            b"Content-Length: 0x5", b"Content-Length: 99999999999999999999999",
                            b"Content-Length: 2000000", b"Content-Length: 100",
                            b"Content-Length: 1", b"Content-Length: 5, 5", b"Content-Length:",
                            b"Content-Length: 5\r\nTransfer-Encoding: chunked"])
            data = b"POST " + t + b" HTTP/1.1\r\n" + host + cl + b"\r\n\r\nhello"
        elif how == "chunked":
            te = self.pick([b"chunked", b"chunked, chunked", b"xchunked", b"gzip",
                            b"chunked\r\nTransfer-Encoding: identity", b"identity, chunked",
                            b"chunked\r\nContent-Length: 3"])
            chunks = self.pick([b"zz\r\nhello\r\n0\r\n\r\n", b"-5\r\nhello\r\n0\r\n\r\n",
                                b"5\r\nhello\r\n", b"ffffffffffffffffffff\r\nx\r\n0\r\n\r\n",
                                b"5;e=\x00\r\nhello\r\n0\r\n\r\n", b"5\r\nhelloXX0\r\n\r\n",
                                b"5\r\nhel\r\n0\r\n\r\n", b"0x5\r\nhello\r\n0\r\n\r\n", b"\r\n\r\n",
                                b"5 \r\nhello\r\n0\r\n\r\n", b"100000000\r\nx",
                                b"0\r\nX-T: \x00\r\n\r\n", b"5\nhello\n0\n\n"])
            data = b"POST " + t + b" HTTP/1.1\r\n" + host + b"Transfer-Encoding: " + te + \
                b"\r\n\r\n" + chunks
        elif how == "truncated":
            full = http_request("POST", t, b'{"preset":"tiny"}', "application/json")
            data = full[:self.rng.randrange(1, full.index(b"\r\n\r\n") + 2)]
        else:
            data = self.pick([b"GET http://127.0.0.1" + t + b" HTTP/1.1\r\n",
                              b"GET 127.0.0.1:80 HTTP/1.1\r\n", b"OPTIONS * HTTP/1.1\r\n",
                              b"GET ?x=1 HTTP/1.1\r\n", b"GET x" + t + b" HTTP/1.1\r\n",
                              b"CONNECT 127.0.0.1:22 HTTP/1.1\r\n"]) + host + b"\r\n"
        return Case(f"malformed/{how}", f"malformed HTTP ({how})", data, "error_or_close")

    def non_http(self):
        how = self.pick(["random", "printable", "tls", "h2", "ssh", "zeros", "ff", "newlines",
                         "other_protocol"])
        n = self.rng.randint(1, 4096)
        data = {
            "random": lambda: self.rng.randbytes(n),
            "printable": lambda: bytes(self.rng.choice(range(32, 127)) for _ in range(n)),
            "tls": lambda: bytes.fromhex("16030100a5010000a10303") + self.rng.randbytes(200),
            "h2": lambda: b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n\x00\x00\x00\x04\x00\x00\x00\x00\x00",
            "ssh": lambda: b"SSH-2.0-OpenSSH_9.2p1 Debian-2\r\n",
            "zeros": lambda: b"\x00" * n,
            "ff": lambda: b"\xff" * n,
            "newlines": lambda: b"\r\n" * (n // 2 + 1),
            "other_protocol": lambda: self.pick([b"EHLO x\r\n", b"*1\r\n$4\r\nPING\r\n",
                                                 b"\x05\x01\x00", b"stats\r\n"]),
        }[how]()
        return Case(f"non-http/{how}", f"non-HTTP bytes ({how}, {len(data)} bytes)", data,
                    "error_or_close")
