// The browser as an attacker (docs/reliability.md, "Threat model"): any web page a user opens can
// send state-changing requests to a tokenless server on 127.0.0.1, either cross-site (its Origin
// names the other site) or through DNS rebinding (its Host names the attacker's domain, resolved
// to 127.0.0.1). These checks refuse both; curl and scripts send no Origin and a loopback Host.
// A body must also come in a media type its route documents (a form or text/plain post, which
// a page may send without a CORS preflight, is not JSON or CSV here).
// Pure functions of the request, safe from any thread.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/http_types.hpp"
#include "api/router.hpp"

namespace repose::api {

// The host of a Host header value, lower-cased, without its port or IPv6 brackets:
// "LocalHost:8080" -> "localhost", "[::1]:80" -> "::1". "" when the value is not a host[:port].
std::string host_of(std::string_view host_header);

// The names a Host header may give for a server bound to the loopback address `bound`
// ("127.0.0.1", "localhost", "::1", and `bound` itself when it is another loopback address).
std::vector<std::string> loopback_host_names(const std::string& bound);

// The refusal of any request, reads included, through DNS rebinding (a page whose own domain
// was re-resolved to 127.0.0.1 reads what it fetches): 403 host_not_allowed when `allowed_hosts`
// is not empty and the Host header (required) names none of them; else nullopt.
std::optional<Response> host_refusal(const Request& request,
                                     const std::vector<std::string>& allowed_hosts);

// The refusal of a state-changing request that a web page on another origin could have sent, or
// nullopt when it may proceed:
// - host_refusal's;
// - 403 cross_origin when an Origin header is present and is not http:// or https:// followed by
//   the request's own Host ("null" included: sandboxed frames, file: pages).
std::optional<Response> cross_site_refusal(const Request& request,
                                           const std::vector<std::string>& allowed_hosts);

// The refusal of a body in a media type its route does not document: 415 unsupported_media_type
// naming Content-Type and the accepted types, when `accepted` (the route's RouteDoc::body) is not
// empty and the request states a Content-Type (parameters such as charset ignored, case
// insensitive) that is none of them. A request without Content-Type is read as the route's type.
std::optional<Response> media_type_refusal(const Request& request,
                                           const std::vector<Content>& accepted);

}  // namespace repose::api
