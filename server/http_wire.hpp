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

}  // namespace repose::server
