// An answer as the bytes an HTTP/1.x server sends: status line, the headers the API's answers
// carry (Server, Content-Type, X-Content-Type-Options, ETag, Cache-Control, Location, Allow,
// Connection, Content-Length) and the body, built in one string for one write. It writes what
// Beast's serializer writes for the same message (tests/server/http_wire_test.cpp compares them),
// at a fraction of the instructions: the answer path of every request. Pure function; thread-safe.
#pragma once

#include <string>

#include "api/http_types.hpp"

namespace repose::server {

// `version` is 10 or 11. keep_alive false adds "Connection: close" on HTTP/1.1; true adds
// "Connection: keep-alive" on HTTP/1.0. A HEAD answer (head) has the GET's Content-Length and no
// body. Content-Length is always sent (0 for a 304, whose body the router emptied), as Beast did.
std::string wire_response(const api::Response& response, unsigned version, bool keep_alive,
                          bool head);

// The status line and headers of wire_response (everything before the body), for a write that
// sends the body from where it lies (a second buffer of the same write: no copy of the answer).
// wire_header(r, ...) + r.body == wire_response(r, ..., false).
// It reserves room for a body of at most kInlineBodyBytes, which the session appends (one
// buffer); a larger body goes out as the write's second buffer.
inline constexpr std::size_t kInlineBodyBytes = 4096;
std::string wire_header(const api::Response& response, unsigned version, bool keep_alive);

}  // namespace repose::server
