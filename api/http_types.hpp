// Request and Response as the handlers see them: plain values, no sockets, so every handler can
// be called directly from a test. The server converts to and from Beast messages.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>

namespace repose::api {

struct Request {
  std::string method;  // "GET", "POST", "DELETE", ...
  std::string path;    // the target without its query string, e.g. "/v1/jobs/3"
  std::map<std::string, std::string> query;  // decoded query parameters (last one wins)
  std::string body;
  std::string content_type;
  std::string accept;
  std::string authorization;
  std::string if_none_match;  // the If-None-Match header, for conditional GETs (api/etag.hpp)
  std::string host;           // the Host header ("" when absent)
  std::string origin;         // the Origin header a browser adds ("" when absent: curl, scripts)
  std::optional<std::string> idempotency_key;  // the Idempotency-Key header, when sent
  std::map<std::string, std::string> path_params;  // filled by the router: {id} -> "3"
  // Requested (from another thread) when nobody waits for the answer any more: the client hung
  // up or the server is stopping. Long-running handlers stop their work then; none: never set.
  std::stop_token stop;
  // A long-poll asked again (Response::wait_until): the deadline its first answer set; once it is
  // past, the handler answers whatever stands.
  std::optional<std::chrono::steady_clock::time_point> wait_deadline;
};

struct Response {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::string etag;           // the ETag header (quotes included), or "" for none
  std::string cache_control;  // the Cache-Control header, or "" for none
  std::string location;       // the Location header (what a 202 queued: /v1/jobs/7), or ""
  std::string allow;          // the Allow header of a 405 (the path's methods), or ""
  // Not an answer yet (a long-poll, GET /v1/jobs/{id}?wait_s=): the server asks the handler again,
  // with Request::wait_deadline set to this, when a job ends or this time comes, without holding
  // a thread meanwhile.
  std::optional<std::chrono::steady_clock::time_point> wait_until;
};

// Splits "path?a=1&b=x%20y" into the request's path and decoded query map ('+' is a space in the
// query only). Returns false when the target is not an origin-form path, a %-escape is
// malformed, or a decoded path, name or value is not valid UTF-8 (so every string a handler sees
// can be echoed in JSON).
bool parse_target(std::string_view target, Request* request);

}  // namespace repose::api
