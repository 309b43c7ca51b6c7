// Router: the table of routes of the HTTP API. A route is a method, a path pattern with {name}
// segments, a handler (a plain function of Request -> Response) and the facts the OpenAPI
// document is generated from, so every routed path is documented by construction.
// Add routes before serving; dispatch() is then const and safe from many threads.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "api/http_types.hpp"
#include "api/param_doc.hpp"

namespace repose::api {

// A body's media type and the JSON Schema of its content (text bodies: a string schema whose
// description gives the format).
struct Content {
  std::string media_type;
  nlohmann::json schema;
  // A request body of this media type may be this long (bytes); 0: the server's limit (1 MiB).
  std::size_t max_body_bytes = 0;
};

// An application/json body whose content follows `schema`.
inline Content json_content(nlohmann::json schema) {
  return {"application/json", std::move(schema)};
}

// What the OpenAPI document says about a route. `query` is also the list of query parameters
// the handler accepts and reads (api/query.hpp's param_* readers), so both come from one table.
struct RouteDoc {
  std::string summary{};
  std::vector<ParamDoc> query{};
  std::string description{};        // more than the summary says, or ""
  std::vector<int> responses{};     // the 2xx statuses and the errors particular to this route
  std::vector<Content> produces{};  // the 2xx body per media type (Accept picks among several)
  std::vector<Content> body{};      // the request body per accepted media type; empty: none
  std::vector<ParamDoc> headers{};  // request headers the handler reads (Idempotency-Key)
};

using Handler = std::function<Response(const Request&)>;

struct Route {
  std::string method;
  std::string pattern;  // "/v1/jobs/{id}"
  Handler handler;
  RouteDoc doc;
  bool mutating = false;  // needs the bearer token when the server has one
  // Takes seconds of CPU or a long write (a leave-one-out diagnosis, a 100 000-row import): the
  // server answers it on a compute thread, never on an io thread.
  bool long_running = false;
};

// A route's path pattern split once into its segments (a "{name}" segment is a parameter), so
// that matching a request allocates nothing.
struct PathPattern {
  std::vector<std::string> segments;  // a parameter's name without the braces
  std::vector<bool> parameter;
};

class Router {
 public:
  void add(Route route);
  // Requires `Authorization: Bearer <token>` on mutating routes (empty token: no auth).
  void set_token(std::string token) { token_ = std::move(token); }
  // Refuses requests a web page could have sent (api/cross_site.hpp): a state-changing one with a
  // foreign Origin always, and any one whose Host names none of `hosts` when `hosts` is not
  // empty (a server on loopback passes its loopback names: DNS rebinding, which reads too).
  void set_allowed_hosts(std::vector<std::string> hosts) { allowed_hosts_ = std::move(hosts); }

  // Where internal failures are reported in full (the client gets only a reference to them).
  void set_error_log(std::function<void(const std::string&)> log) { error_log_ = std::move(log); }

  // Finds the route, fills request.path_params, checks auth, the Host, (on mutating routes) the
  // request's Origin and the body's media type against the route's documented ones, runs the handler and turns every exception into the JSON error
  // format: an ApiError as it says, a full disk 507 and a busy database 503 (both retryable),
  // anything else 500. A GET's 200 answer carries an ETag and Cache-Control: no-cache, and
  // becomes a 304 with no body when If-None-Match names its tag (api/etag.hpp). Messages of
  // unexpected failures (SQL text, file names) go to the error log, never to the client. Never
  // throws. *pattern receives the matched pattern (for metrics), or "unmatched".
  Response dispatch(Request& request, std::string* pattern = nullptr) const noexcept;

  // The body limit of a request, from its request line and Content-Type alone (the server asks
  // before reading the body): the matched route's max_body_bytes for that media type (a request
  // without Content-Type: the route's first), or `fallback` (no such route, or 0 there).
  // Allocates nothing; safe from many threads.
  std::size_t body_limit(std::string_view method, std::string_view target,
                         std::string_view content_type, std::size_t fallback) const noexcept;

  // The long_running route this request names, or nullptr (none matches, or it is not long).
  const Route* long_running_route(const Request& request) const noexcept;

  const std::vector<Route>& routes() const { return routes_; }

 private:
  Response internal_error(const std::string& route, const std::string& detail) const;

  std::vector<Route> routes_;
  std::vector<PathPattern> patterns_;  // routes_[i]'s pattern, split
  std::string token_;
  std::vector<std::string> allowed_hosts_;
  std::function<void(const std::string&)> error_log_;
};

}  // namespace repose::api
